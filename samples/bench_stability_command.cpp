// Which shadow method survives which failure case. Every (method, case) cell is scored by
// bench::scoreStabilityCase (worst light's interior error against the Embree reference, stencil
// overflow detection on case 6, flicker along the light path on case 9); one pass rule decides the
// marks, and the per-method "where it fails and why" list is derived from the failed cells: the
// reason texts are fixed per failure mode (case number, refined for method families), but which of
// them appear is decided by the measurements alone. A method that throws on a case is recorded as
// an error cell, not an abort, so one broken combination does not hide the rest of the table.
#include "bench_stability_command.h"

#include "gpu_scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

#include "cli_options.h"
#include "gpu_session.h"
#include "progress.h"
#include "stability_cases.h"

namespace svgen::cli {
namespace {

constexpr double kThresholdPercent = 0.1;
// Group 10 (judged on total error, edges included): a tenth of the interior threshold, a shadow
// edge displaced by one pixel along a few rails already costs more.
constexpr double kTotalThresholdPercent = 0.01;

struct Cell {
    bool ran = false;
    std::string error;  // non-empty: the method threw
    bench::CaseScore score;
};

struct Table {
    std::vector<bench::StabilityCase> cases;  // meshes dropped after the run (only metadata kept)
    std::vector<bench::StabilityMethod> methods;
    std::vector<std::vector<Cell>> cells;  // [case][method]
};

bool overflowDetected(const bench::CaseScore& s) { return s.overflowPixels > 0; }

// The error a case is judged on: interior, or total (edges included) for group 10.
double judgedPercent(const bench::StabilityCase& c, const bench::CaseScore& s) {
    return c.judgeTotalError ? s.totalErrorPercent : s.interiorErrorPercent;
}

// The pass rule: interior error within the threshold; beyond the stencil limit a detected
// overflow also counts as handled; along a light path no flicker beyond the reference's.
bool passes(const bench::StabilityCase& c, const Cell& cell) {
    if (!cell.ran || !cell.error.empty()) return false;
    const bench::CaseScore& s = cell.score;
    const bool accurate = s.interiorErrorPercent <= kThresholdPercent;
    if (c.judgeTotalError) return accurate && s.totalErrorPercent <= kTotalThresholdPercent;
    if (!c.lightPath.empty()) return accurate && s.flicker <= s.referenceFlicker;
    if (c.beyondStencilLimit) return accurate || overflowDetected(s);
    return accurate;
}

std::string percent(double v) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(v < 10.0 ? 3 : 1) << v << "%";
    return s.str();
}

std::string markdownCell(const bench::StabilityCase& c, const Cell& cell) {
    if (!cell.ran) return "–";
    if (!cell.error.empty()) return "error";
    const bench::CaseScore& s = cell.score;
    std::string text = c.judgeTotalError ? "total " + percent(s.totalErrorPercent) : percent(s.interiorErrorPercent);
    if (!c.lightPath.empty()) text = std::to_string(s.flicker) + " flicker, " + text;
    if (c.beyondStencilLimit && s.overflowPixels >= 0) text += overflowDetected(s) ? " (overflow detected)" : " (not detected)";
    return text + (passes(c, cell) ? " ✓" : " ✗");
}

// Why a method fails a case: a fixed text per failure mode, refined for method families.
std::string failureReason(const bench::StabilityMethod& m, const bench::StabilityCase& c) {
    const bool shadowMap = m.method == ShadowMethod::ShadowMap;
    if (!c.lightPath.empty()) return "shadow edges flicker as the light moves (pixels flip where the reference is steady)";
    if (c.number == 10) {
        if (shadowMap) return "texels and depth bias displace the long edges of thin shadows under a low light";
        if (m.method == ShadowMethod::VertexNormal) return "extrusion by smoothed normals moves silhouettes, so thin shadows shift or vanish";
        return "shadow edges of thin casters displaced under a low light";
    }
    if (shadowMap) {
        switch (c.number) {
            case 5: return "texels stretch over receivers at grazing incidence / around an enclosed light: aliasing and bias leaks";
            case 3:
            case 4: return "depth bias against thin, open or coplanar geometry: acne or light leaking at contacts";
            case 7: return "depth-map precision at large coordinates or with an extreme near plane";
            default: return "map resolution and bias: shadow edges and contact shadows off by more than a pixel";
        }
    }
    if (m.finiteFar) return "the finite far plane clips far caps and side ends, so counts behind the surface are lost";
    if (m.method == ShadowMethod::VertexNormal && (c.number == 8 || c.number == 3 || c.number == 4))
        return "extrusion by smoothed vertex normals disagrees with the faces' facing: the volume tears on coarse or irregular meshes";
    switch (c.number) {
        case 1: return "the eye is inside a volume the near plane cuts: counting from the eye (z-pass) starts wrong";
        case 2: return "volumes reach past the far plane";
        case 3: return "open, non-manifold or seamed geometry leaves the volume unclosed";
        case 4: return "degenerate, edge-on or coplanar faces: facing and depth ties decided inconsistently";
        case 5: return "light inside a closed mesh (caps alone bound the volume) or grazing light";
        case 6: return c.beyondStencilLimit ? "256+ overlapping volumes wrap the 8-bit stencil, and the wrap went undetected"
                                            : "overlapping volumes miscounted below the stencil limit";
        case 7: return "float precision: large coordinates or a tiny near plane";
        case 8: return "coarse mesh: the volume disagrees with the faces' facing";
        default: return "mismatch against the reference";
    }
}

void writeCsv(const std::string& path, const Table& t) {
    std::ostringstream f;
    f << "case,number,analytic,method,width,height,frames,interior_error_pct,boundary_error_pct,interior_mismatches,"
         "interior_pixels,reference_shadow_pixels,beyond_stencil_limit,overflow_pixels,flicker,reference_flicker,"
         "zfail_parts,zpass_parts,pass,error,total_error_pct,total_mismatches,geometry_pixels\n";
    f << std::setprecision(6);
    for (size_t ci = 0; ci < t.cases.size(); ++ci) {
        const bench::StabilityCase& c = t.cases[ci];
        for (size_t mi = 0; mi < t.methods.size(); ++mi) {
            const Cell& cell = t.cells[ci][mi];
            if (!cell.ran) continue;
            const bench::CaseScore& s = cell.score;
            const size_t frames = c.lightPath.empty() ? 1 : c.lightPath.size();
            f << c.id << "," << c.number << "," << c.analytic << "," << t.methods[mi].label << "," << c.width << ","
              << c.height << "," << frames << "," << s.interiorErrorPercent << "," << s.boundaryErrorPercent << ","
              << s.interiorMismatches << "," << s.interiorPixels << "," << s.referenceShadowPixels << ","
              << c.beyondStencilLimit << "," << s.overflowPixels << "," << s.flicker << "," << s.referenceFlicker << ","
              << s.zfailParts << "," << s.zpassParts << "," << passes(c, cell) << ",\"" << cell.error << "\","
              << s.totalErrorPercent << "," << s.totalMismatches << "," << s.geometryPixels << "\n";
        }
    }
    if (!f) throw UsageError("cannot write '" + path + "'");
}

void writeFailureList(std::ostream& f, const Table& t) {
    f << "\n## Where each method fails and why\n\n";
    for (size_t mi = 0; mi < t.methods.size(); ++mi) {
        std::map<std::string, std::vector<std::string>> byReason;  // reason -> failing case ids
        std::vector<std::string> reasonsInOrder;
        for (size_t ci = 0; ci < t.cases.size(); ++ci) {
            const Cell& cell = t.cells[ci][mi];
            if (!cell.ran || passes(t.cases[ci], cell)) continue;
            const std::string reason =
                cell.error.empty() ? failureReason(t.methods[mi], t.cases[ci]) : "the method failed to run: " + cell.error;
            if (!byReason.count(reason)) reasonsInOrder.push_back(reason);
            byReason[reason].push_back(t.cases[ci].id + " (" + markdownCell(t.cases[ci], cell) + ")");
        }
        f << "- **" << t.methods[mi].label << "**: ";
        if (reasonsInOrder.empty()) {
            f << "passes every case run.\n";
            continue;
        }
        f << "fails " << std::accumulate(reasonsInOrder.begin(), reasonsInOrder.end(), size_t(0),
                                          [&](size_t n, const std::string& r) { return n + byReason[r].size(); })
          << " case(s).\n";
        for (const std::string& r : reasonsInOrder) {
            f << "  - " << r << ": ";
            for (size_t k = 0; k < byReason[r].size(); ++k) f << (k ? ", " : "") << byReason[r][k];
            f << "\n";
        }
    }
}

std::string capitalized(std::string s) {
    if (!s.empty()) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
    return s;
}

void writeMarkdown(const std::string& path, const Table& t, const std::string& device) {
    std::ostringstream f;
    f << "# Stability suite\n\n";
    f << "Device: " << device << ". Interior error: worst light's share of interior pixels whose mask differs from the "
         "Embree reference (boundary band and grazing pixels excluded). ✓: within " << kThresholdPercent
      << "% (case 6 beyond the stencil limit: or the overflow detected; case 9: also no flicker beyond the reference's, "
         "whose own A-B-A flips are listed in stability.csv; group 10: total error, every geometry pixel with shadow "
         "edges included, within " << kTotalThresholdPercent << "%). – : not run.\n\n";
    f << "| case |";
    for (const bench::StabilityMethod& m : t.methods) f << " " << m.label << " |";
    f << "\n|---|";
    for (size_t mi = 0; mi < t.methods.size(); ++mi) f << "---|";
    f << "\n";
    for (size_t ci = 0; ci < t.cases.size(); ++ci) {
        f << "| " << t.cases[ci].id << " |";
        for (size_t mi = 0; mi < t.methods.size(); ++mi) f << " " << markdownCell(t.cases[ci], t.cells[ci][mi]) << " |";
        f << "\n";
    }
    f << "\n## Cases\n\n";
    for (const bench::StabilityCase& c : t.cases)
        f << "- `" << c.id << "` (" << c.width << "x" << c.height << (c.analytic ? ", analytic" : ", real mesh") << "): "
          << c.title << ". " << capitalized(c.why) << ".\n";
    writeFailureList(f, t);
    writeText(path, f.str());
}


// Heat map of log10(judged error %: interior, total for group 10, labelled "T"), 0 drawn at 1e-3;
// rows cases (top first), columns methods.
std::string heatMapScript(const Table& t, const std::string& png, const std::string& device) {
    const size_t nc = t.cases.size(), nm = t.methods.size();
    std::ostringstream s;
    s << "set terminal pngcairo size " << 260 + 130 * nm << "," << 160 + 34 * nc << " font ',10'\nset output " << gnuplotString(png)
      << "\n";
    s << "set title " << gnuplotString("svgen stability: log10 interior error %, T: total error (" + device + ")") << "\n";
    s << "set xrange [-0.5:" << nm - 0.5 << "]\nset yrange [" << nc - 0.5 << ":-0.5]\nset cbrange [-3:2]\n";
    s << "set palette defined (-3 '#1a9850', -1 '#d9ef8b', 0 '#fee08b', 1 '#f46d43', 2 '#a50026')\n";
    s << "set cblabel 'log10(error %); 0 shown as -3'\nset xtics rotate by 30 right\nset tics scale 0\n";
    s << "set xtics (";
    for (size_t mi = 0; mi < nm; ++mi) s << (mi ? ", " : "") << gnuplotString(t.methods[mi].label) << " " << mi;
    s << ")\nset ytics (";
    for (size_t ci = 0; ci < nc; ++ci) s << (ci ? ", " : "") << gnuplotString(t.cases[ci].id) << " " << ci;
    s << ")\n$map << EOD\n";
    std::ostringstream labels;
    for (size_t ci = 0; ci < nc; ++ci) {
        for (size_t mi = 0; mi < nm; ++mi) {
            const Cell& cell = t.cells[ci][mi];
            const bool value = cell.ran && cell.error.empty();
            const double judged = judgedPercent(t.cases[ci], cell.score);
            s << (mi ? " " : "") << (value ? std::log10(std::max(judged, 1e-3)) : NAN);
            if (value)
                labels << mi << " " << ci << " \"" << (t.cases[ci].judgeTotalError ? "T " : "") << percent(judged)
                       << (passes(t.cases[ci], cell) ? "" : " x") << "\"\n";
        }
        s << "\n";
    }
    s << "EOD\n$labels << EOD\n" << labels.str() << "EOD\n";
    s << "plot $map matrix with image notitle, $labels using 1:2:3 with labels font ',8' notitle\n";
    return s.str();
}

void printCell(const bench::StabilityCase& c, const bench::StabilityMethod& m, const Cell& cell) {
    std::cout << std::left << std::setw(28) << c.id << std::setw(18) << m.label << std::right;
    if (!cell.error.empty()) {
        std::cout << "error: " << cell.error << "\n";
        return;
    }
    const bench::CaseScore& s = cell.score;
    std::cout << "interior " << std::setw(8) << percent(s.interiorErrorPercent) << "  boundary " << std::setw(8)
              << percent(s.boundaryErrorPercent) << "  total " << std::setw(8) << percent(s.totalErrorPercent);
    if (s.overflowPixels >= 0) std::cout << "  overflow px " << s.overflowPixels;
    if (s.flicker >= 0) std::cout << "  flicker " << s.flicker << " (reference " << s.referenceFlicker << ")";
    std::cout << (passes(c, cell) ? "  pass" : "  FAIL") << "\n";
}

std::vector<bench::StabilityMethod> selectedMethods(const std::vector<std::string>& labels) {
    if (labels.empty()) return bench::stabilityMethods();
    std::vector<bench::StabilityMethod> out;
    for (const std::string& l : labels) {
        try {
            out.push_back(bench::stabilityMethod(l));
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
    }
    return out;
}

std::vector<bench::StabilityCase> selectedCases(const BenchStabilityOptions& o) {
    std::vector<std::string> skipped;
    std::vector<bench::StabilityCase> cases;
    try {
        cases = bench::stabilityCases(o.quick, o.cases, &skipped);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    for (const std::string& s : skipped) std::cerr << "note: case '" << s << "' skipped: its mesh file is not installed\n";
    return cases;
}

void runCase(GpuSession& gpu, Table& t, size_t ci, const BenchStabilityOptions& o, Progress& progress) {
    bench::StabilityCase& c = t.cases[ci];
    const int before = int(ci * t.methods.size());
    progress.show(before, c.id + ": reference");
    const bench::CaseReference ref = bench::stabilityReference(c);
    Scene scene;
    scene.mesh = c.mesh;
    scene.animation = c.animation;
    GpuScene gpuScene(gpu.renderer(), scene);
    const bench::RenderCall render = [&](const FrameSettings& s) {
        FrameSettings with = s;
        with.cuts.tileCulling = tileCullingFrom(o.tileCull);
        return gpuScene.render(with, c.time);
    };
    for (size_t mi = 0; mi < t.methods.size(); ++mi) {
        Cell& cell = t.cells[ci][mi];
        cell.ran = true;
        progress.show(before + int(mi), c.id + ": " + t.methods[mi].label);
        try {
            cell.score = bench::scoreStabilityCase(render, c, ref, t.methods[mi]);
        } catch (const std::exception& e) {
            cell.error = e.what();
        }
        progress.interrupt();
        printCell(c, t.methods[mi], cell);
    }
    c.mesh = {};  // keep the metadata only
}

}  // namespace

void addBenchStabilityCommand(CLI::App& app, BenchStabilityOptions& o) {
    app.add_option("--out-dir", o.outDir, "where stability.csv, stability.md and stability.png go");
    app.add_flag("--quick", o.quick, "small images and a 30-step light path (the CTest sizes)");
    app.add_option("--method", o.methods,
                   "only these methods (repeatable): auto, zfail, zfail-finite-far, zpass, cpu-zfail, vertex-normal, "
                   "shadowmap-512, shadowmap-2048");
    app.add_option("--case", o.cases, "only these cases (repeatable), e.g. 1-eye-in-volume");
    app.add_option("--tile-cull", o.tileCull, "tile culling for the volume methods: auto (default), on, off (the committed table: auto)")
        ->check(CLI::IsMember({"auto", "on", "off"}));
    addDeviceOptions(app, o.device, o.validate);
}

int runBenchStability(const BenchStabilityOptions& o) {
    Table t;
    t.methods = selectedMethods(o.methods);
    OutputFiles outputs;  // checked before the cases' meshes are loaded
    outputs.folder(o.outDir, "--out-dir");
    t.cases = selectedCases(o);
    if (t.cases.empty()) throw UsageError("no stability case to run");
    GpuSession gpu(o.device, validationRequested(o.validate));
    t.cells.assign(t.cases.size(), std::vector<Cell>(t.methods.size()));
    Progress progress(int(t.cases.size() * t.methods.size()));  // on a terminal only
    for (size_t ci = 0; ci < t.cases.size(); ++ci) runCase(gpu, t, ci, o, progress);
    progress.show(progress.total(), "done");
    const std::string csv = o.outDir + "/stability.csv", md = o.outDir + "/stability.md", gp = o.outDir + "/stability.gp",
                      png = o.outDir + "/stability.png";
    writeCsv(outputs.add(csv), t);
    const std::string device = gpu.deviceName();
    writeMarkdown(outputs.add(md), t, device);
    const int rc = plotChart(outputs, gp, png, [&](const std::string& to) { return heatMapScript(t, to, device); });
    // A heat map gnuplot could not draw still leaves the table and the script (exit 3).
    const int status = gpu.exitStatus(rc == 0 ? 0 : 3);
    if (status == 0 || status == 3) outputs.commit();
    std::cout << "wrote " << csv << ", " << md << (rc == 0 ? " and " + png : " (gnuplot failed; chart script in " + gp + ")")
              << "\n";
    return status;
}

}  // namespace svgen::cli
