// OBJ, OFF, STL and PLY import.
//
// Design: the whole file is read into memory once (capped at 4 GiB) and parsed from a
// string_view; text formats go through a line reader (OBJ, OFF) or a whitespace tokenizer that
// tracks line numbers (ASCII STL, ASCII PLY), binary data through a bounds-checked byte cursor.
// Numbers are parsed with std::from_chars and must consume the whole token. Geometry goes
// through one MeshBuilder that enforces the vertex/triangle limits and the scene budget,
// rejects non-finite positions and fan-triangulates polygons (v0, vi, vi+1), which keeps their
// winding. Counts read from headers are checked against the bytes actually left in the file
// before anything is reserved, so a hostile header cannot trigger a giant allocation. Failures
// throw LoadError internally and come out of loadMeshFile as one line; the scene is only
// replaced on success.
#include "mesh_import.h"

#include "load_guard.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace svgen {
namespace {

[[noreturn]] void fail(const std::string& message) { throw LoadError(message); }

constexpr uint64_t kMaxHeaderCount = uint64_t(1) << 26;  // vertices/faces/elements a header may declare
constexpr uint64_t kMaxTriangles = uint64_t(1) << 26;
constexpr uint64_t kMaxVertices = 3 * kMaxTriangles;  // STL emits three vertices per triangle
constexpr uint64_t kMaxPolygon = uint64_t(1) << 20;   // vertices in one polygon
constexpr uint64_t kMaxFileBytes = uint64_t(1) << 32;
const glm::vec3 kNeutralColor(0.8f);

std::string readFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail("cannot read '" + path + "': no such file");
    if (std::filesystem::is_directory(path, ec)) fail("cannot read '" + path + "': it is a folder, not a file");
    if (!std::filesystem::is_regular_file(path, ec)) fail("cannot read '" + path + "': not a regular file");
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) fail("cannot read '" + path + "': " + ec.message());
    if (size > kMaxFileBytes) fail("cannot read '" + path + "': file is larger than 4 GiB");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot read '" + path + "': cannot open file");
    std::string data(size_t(size), '\0');
    if (size && !in.read(&data[0], std::streamsize(size))) fail("cannot read '" + path + "': read error");
    return data;
}

// --- Text helpers ----------------------------------------------------------------------------

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool isSpace(char c) { return isBlank(c) || c == '\n'; }

// A token quoted for an error message: at most 32 characters, control bytes replaced.
std::string quote(std::string_view token) {
    std::string out = "'";
    for (size_t i = 0; i < token.size() && i < 32; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        out += (c < 0x20 || c >= 0x7f) ? '?' : char(c);
    }
    if (token.size() > 32) out += "...";
    return out + "'";
}

bool equalsNoCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

std::string_view stripPlus(std::string_view t) {
    return t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+' ? t.substr(1) : t;
}

bool parseDouble(std::string_view token, double& out) {
    token = stripPlus(token);
    if (token.empty()) return false;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), out);
    return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

bool parseInt(std::string_view token, int64_t& out) {
    token = stripPlus(token);
    if (token.empty()) return false;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), out);
    return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

void splitTokens(std::string_view line, std::vector<std::string_view>& tokens) {
    tokens.clear();
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        const size_t start = i;
        while (i < line.size() && !isSpace(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
}

std::string_view skipBom(std::string_view text) {
    return text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text;
}

// Lines with '#' comments cut off; line numbers count from 1.
struct LineReader {
    std::string_view text;
    size_t pos = 0;
    size_t line = 0;

    bool next(std::string_view& out) {
        if (pos >= text.size()) return false;
        ++line;
        size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        out = text.substr(pos, end - pos);
        pos = end + 1;
        const size_t hash = out.find('#');
        if (hash != std::string_view::npos) out = out.substr(0, hash);
        return true;
    }
    // The next line that has tokens; false at the end of the text.
    bool nextTokens(std::vector<std::string_view>& tokens) {
        std::string_view l;
        while (next(l)) {
            splitTokens(l, tokens);
            if (!tokens.empty()) return true;
        }
        return false;
    }
    size_t remaining() const { return pos >= text.size() ? 0 : text.size() - pos; }
};

// Whitespace-separated tokens across lines; line is the line of the last token returned.
struct TokenReader {
    std::string_view text;
    size_t pos = 0;
    size_t line = 1;
    size_t lineAtPos = 1;

    bool next(std::string_view& token) {
        while (pos < text.size() && isSpace(text[pos])) lineAtPos += text[pos++] == '\n';
        if (pos >= text.size()) return false;
        const size_t start = pos;
        while (pos < text.size() && !isSpace(text[pos])) ++pos;
        token = text.substr(start, pos - start);
        line = lineAtPos;
        return true;
    }
    void skipLine() {
        while (pos < text.size() && text[pos] != '\n') ++pos;
    }
    size_t remaining() const { return text.size() - pos; }
};

// --- Mesh building ---------------------------------------------------------------------------

struct MeshBuilder {
    Scene& scene;
    const SceneBudget& budget;

    // False when p is not finite (the caller reports where).
    bool addVertex(double x, double y, double z) {
        const glm::vec3 p{float(x), float(y), float(z)};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
        if (scene.mesh.positions.size() >= kMaxVertices) fail("mesh has more than " + std::to_string(kMaxVertices) + " vertices");
        scene.mesh.positions.push_back(p);
        holdToBudget();
        return true;
    }
    void addTriangle(uint32_t a, uint32_t b, uint32_t c) {
        if (scene.mesh.indices.size() / 3 >= kMaxTriangles)
            fail("mesh has more than " + std::to_string(kMaxTriangles) + " triangles");
        scene.mesh.indices.insert(scene.mesh.indices.end(), {a, b, c});
        holdToBudget();
    }
    void holdToBudget() const {
        enforceBudget(budget, scene.mesh.positions.size(), scene.mesh.triangleCount(), "mesh file has at least", "");
    }
    void addFan(const std::vector<uint32_t>& polygon) {
        for (size_t i = 1; i + 1 < polygon.size(); ++i) addTriangle(polygon[0], polygon[i], polygon[i + 1]);
    }
    void note(bool& once, const std::string& text) {
        if (!once) scene.notes.push_back(text);
        once = true;
    }
    void finish() {
        if (scene.mesh.triangleCount() == 0) fail("scene has no triangles");
        scene.mesh.triangleColors.assign(scene.mesh.triangleCount(), kNeutralColor);
    }
};

std::string at(const std::string& path, size_t line) { return "'" + path + "' line " + std::to_string(line) + ": "; }

// --- OBJ -------------------------------------------------------------------------------------

struct ObjParser {
    const std::string& path;
    MeshBuilder builder;
    LineReader lines;
    std::vector<std::string_view> tokens;
    std::vector<uint32_t> polygon;
    std::vector<std::pair<uint64_t, size_t>> forward;  // (0-based index, line) past the vertices seen so far
    bool notedLines = false, notedPoints = false, notedShort = false, notedUnknown = false;

    void vertex() {
        double c[3];
        if (tokens.size() < 4) fail(at(path, lines.line) + "vertex needs three coordinates");
        for (int i = 0; i < 3; ++i)
            if (!parseDouble(tokens[size_t(i) + 1], c[i]))
                fail(at(path, lines.line) + "bad vertex coordinate " + quote(tokens[size_t(i) + 1]));
        if (!builder.addVertex(c[0], c[1], c[2])) fail(at(path, lines.line) + "vertex position is not finite");
    }

    uint32_t faceIndex(std::string_view ref) {
        const size_t slash = ref.find('/');
        const std::string_view head = ref.substr(0, slash);
        int64_t index = 0;
        if (!parseInt(head, index)) fail(at(path, lines.line) + "bad face vertex " + quote(ref));
        if (slash != std::string_view::npos) checkAttributeRefs(ref.substr(slash + 1), ref);
        const int64_t count = int64_t(builder.scene.mesh.positions.size());
        if (index == 0) fail(at(path, lines.line) + "face index 0 is invalid (OBJ indices start at 1)");
        const int64_t resolved = index < 0 ? count + index : index - 1;
        if (resolved < 0 || uint64_t(resolved) >= kMaxVertices)
            fail(at(path, lines.line) + "face index " + std::to_string(index) + " out of range");
        if (resolved >= count) forward.emplace_back(uint64_t(resolved), lines.line);
        return uint32_t(resolved);
    }

    // "t", "t/n", "/n" after the position index: each part empty or an integer.
    void checkAttributeRefs(std::string_view rest, std::string_view ref) {
        for (int part = 0; part < 2; ++part) {
            const size_t slash = rest.find('/');
            const std::string_view piece = rest.substr(0, slash);
            int64_t ignored = 0;
            if (!piece.empty() && !parseInt(piece, ignored)) fail(at(path, lines.line) + "bad face vertex " + quote(ref));
            if (slash == std::string_view::npos) return;
            rest = rest.substr(slash + 1);
        }
        fail(at(path, lines.line) + "bad face vertex " + quote(ref));
    }

    void face() {
        polygon.clear();
        if (tokens.size() - 1 > kMaxPolygon) fail(at(path, lines.line) + "face has too many vertices");
        for (size_t i = 1; i < tokens.size(); ++i) polygon.push_back(faceIndex(tokens[i]));
        if (polygon.size() < 3) return builder.note(notedShort, "OBJ: skipped faces with fewer than 3 vertices");
        builder.addFan(polygon);
    }

    void statement() {
        const std::string_view key = tokens[0];
        if (key == "v") return vertex();
        if (key == "f" || key == "fo") return face();
        if (key == "l") return builder.note(notedLines, "OBJ: ignored line elements ('l')");
        if (key == "p") return builder.note(notedPoints, "OBJ: ignored point elements ('p')");
        static const char* const kIgnored[] = {"vt", "vn", "vp", "o", "g", "s", "usemtl", "mtllib", "usemap", "maplib",
                                               "lod", "shadow_obj", "trace_obj", "bevel", "c_interp", "d_interp"};
        for (const char* k : kIgnored)
            if (key == k) return;
        builder.note(notedUnknown, "OBJ: ignored unknown statements (first: " + quote(key) + ")");
    }

    void run() {
        while (lines.nextTokens(tokens)) statement();
        const uint64_t count = builder.scene.mesh.positions.size();
        for (const auto& [index, line] : forward)
            if (index >= count) fail(at(path, line) + "face index " + std::to_string(index + 1) + " out of range");
        builder.finish();
    }
};

// --- OFF -------------------------------------------------------------------------------------

struct OffParser {
    const std::string& path;
    MeshBuilder builder;
    LineReader lines;
    std::vector<std::string_view> tokens;
    std::vector<uint32_t> polygon;
    bool notedShort = false;

    // [ST][C][N][4][n]OFF; 4D/nD and binary OFF are rejected.
    void checkHeader(std::string_view header) {
        std::string_view h = header;
        if (h.substr(0, 2) == "ST") h.remove_prefix(2);
        if (h.substr(0, 1) == "C") h.remove_prefix(1);
        if (h.substr(0, 1) == "N") h.remove_prefix(1);
        if (h.substr(0, 1) == "4" || h.substr(0, 1) == "n")
            fail("cannot read '" + path + "': 4D and nD OFF are not supported");
        if (h != "OFF") fail(at(path, lines.line) + "expected an OFF header, found " + quote(header));
    }

    uint64_t count(std::string_view token, const char* what) {
        int64_t n = 0;
        if (!parseInt(token, n) || n < 0) fail(at(path, lines.line) + "bad " + what + " count " + quote(token));
        if (uint64_t(n) > kMaxHeaderCount) fail(at(path, lines.line) + what + " count " + std::to_string(n) + " is too large");
        return uint64_t(n);
    }

    void readCounts(uint64_t& vertices, uint64_t& faces) {
        if (!lines.nextTokens(tokens)) fail("cannot read '" + path + "': file is empty");
        size_t first = 0;
        double probe = 0.0;
        if (parseDouble(tokens[0], probe)) {
            builder.scene.notes.push_back("OFF: file has no OFF header");
        } else {
            checkHeader(tokens[0]);
            if (tokens.size() > 1 && tokens[1] == "BINARY") fail("cannot read '" + path + "': binary OFF is not supported");
            first = 1;
            if (tokens.size() == 1) {
                if (!lines.nextTokens(tokens)) fail("'" + path + "': file ends before the counts");
                first = 0;
            }
        }
        if (tokens.size() < first + 2) fail(at(path, lines.line) + "expected vertex and face counts");
        vertices = count(tokens[first], "vertex");
        faces = count(tokens[first + 1], "face");
        // Shortest records: "0 0 0" per vertex and "0" per face, each with a separator.
        if (vertices * 6 + faces * 2 > lines.remaining() + 7)
            fail(at(path, lines.line) + "counts " + std::to_string(vertices) + " vertices, " + std::to_string(faces) +
                 " faces exceed the file size");
    }

    void vertex(uint64_t i, uint64_t total) {
        if (!lines.nextTokens(tokens))
            fail("'" + path + "': file ends after " + std::to_string(i) + " of " + std::to_string(total) + " vertices");
        double c[3];
        if (tokens.size() < 3) fail(at(path, lines.line) + "vertex needs three coordinates");
        for (int k = 0; k < 3; ++k)
            if (!parseDouble(tokens[size_t(k)], c[k])) fail(at(path, lines.line) + "bad vertex coordinate " + quote(tokens[size_t(k)]));
        if (!builder.addVertex(c[0], c[1], c[2])) fail(at(path, lines.line) + "vertex position is not finite");
    }

    void face(uint64_t i, uint64_t total, uint64_t vertices) {
        if (!lines.nextTokens(tokens))
            fail("'" + path + "': file ends after " + std::to_string(i) + " of " + std::to_string(total) + " faces");
        int64_t n = 0;
        if (!parseInt(tokens[0], n) || n < 0) fail(at(path, lines.line) + "bad face vertex count " + quote(tokens[0]));
        if (uint64_t(n) > tokens.size() - 1)
            fail(at(path, lines.line) + "face lists " + std::to_string(n) + " vertices but the line has " +
                 std::to_string(tokens.size() - 1));
        polygon.clear();
        for (size_t k = 1; k <= size_t(n); ++k) {
            int64_t index = 0;
            if (!parseInt(tokens[k], index)) fail(at(path, lines.line) + "bad face index " + quote(tokens[k]));
            if (index < 0 || uint64_t(index) >= vertices)
                fail(at(path, lines.line) + "face index " + std::to_string(index) + " out of range");
            polygon.push_back(uint32_t(index));
        }
        if (n < 3) return builder.note(notedShort, "OFF: skipped faces with fewer than 3 vertices");
        builder.addFan(polygon);  // any tokens after the indices are a colour: ignored
    }

    void run() {
        uint64_t vertices = 0, faces = 0;
        readCounts(vertices, faces);
        builder.scene.mesh.positions.reserve(size_t(vertices));
        for (uint64_t i = 0; i < vertices; ++i) vertex(i, vertices);
        for (uint64_t i = 0; i < faces; ++i) face(i, faces, vertices);
        builder.finish();
    }
};

// --- STL -------------------------------------------------------------------------------------

uint32_t readU32LE(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

float readF32LE(const unsigned char* p) {
    const uint32_t bits = readU32LE(p);
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
}

void parseStlBinary(const std::string& path, std::string_view data, MeshBuilder& builder) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    if (data.size() < 84) fail("'" + path + "': binary STL is shorter than its 84-byte header");
    const uint64_t count = readU32LE(bytes + 80);
    if (count > kMaxTriangles) fail("'" + path + "': binary STL triangle count " + std::to_string(count) + " is too large");
    const uint64_t need = 84 + 50 * count;
    if (data.size() < need)
        fail("'" + path + "': binary STL is truncated (" + std::to_string(count) + " triangles need " + std::to_string(need) +
             " bytes, file has " + std::to_string(data.size()) + ")");
    enforceBudget(builder.budget, 3 * count, count, "binary STL declares", "");
    if (data.size() > need) builder.scene.notes.push_back("STL: ignored " + std::to_string(data.size() - need) + " trailing bytes");
    builder.scene.mesh.positions.reserve(size_t(3 * count));
    builder.scene.mesh.indices.reserve(size_t(3 * count));
    for (uint64_t t = 0; t < count; ++t) {
        const unsigned char* p = bytes + 84 + 50 * t + 12;  // skip the facet normal
        const uint32_t base = uint32_t(builder.scene.mesh.positions.size());
        for (int v = 0; v < 3; ++v, p += 12)
            if (!builder.addVertex(readF32LE(p), readF32LE(p + 4), readF32LE(p + 8)))
                fail("'" + path + "': triangle " + std::to_string(t) + " has a non-finite vertex");
        builder.addTriangle(base, base + 1, base + 2);
    }
}

struct StlAsciiParser {
    const std::string& path;
    MeshBuilder& builder;
    TokenReader tokens;
    std::vector<uint32_t> polygon;

    std::string_view take(const char* expected) {
        std::string_view t;
        if (!tokens.next(t)) fail("'" + path + "': file ends where '" + expected + "' was expected");
        return t;
    }
    void expect(const char* keyword) {
        const std::string_view t = take(keyword);
        if (!equalsNoCase(t, keyword)) fail(at(path, tokens.line) + "expected '" + keyword + "', found " + quote(t));
    }
    double number() {
        const std::string_view t = take("a number");
        double value = 0.0;
        if (!parseDouble(t, value)) fail(at(path, tokens.line) + "bad number " + quote(t));
        return value;
    }

    // After "facet": normal n n n, outer loop, vertex x y z (3 or more), endloop, endfacet.
    void facet() {
        expect("normal");
        for (int i = 0; i < 3; ++i) number();
        expect("outer");
        expect("loop");
        polygon.clear();
        for (;;) {
            const std::string_view t = take("vertex");
            if (equalsNoCase(t, "endloop")) break;
            if (!equalsNoCase(t, "vertex")) fail(at(path, tokens.line) + "expected 'vertex' or 'endloop', found " + quote(t));
            if (polygon.size() >= kMaxPolygon) fail(at(path, tokens.line) + "facet has too many vertices");
            const double x = number(), y = number(), z = number();
            if (!builder.addVertex(x, y, z)) fail(at(path, tokens.line) + "vertex position is not finite");
            polygon.push_back(uint32_t(builder.scene.mesh.positions.size() - 1));
        }
        if (polygon.size() < 3) fail(at(path, tokens.line) + "facet has fewer than 3 vertices");
        builder.addFan(polygon);
        expect("endfacet");
    }

    // After "solid name": facets until endsolid. False when the file ended without endsolid.
    bool solid() {
        std::string_view t;
        while (tokens.next(t)) {
            if (equalsNoCase(t, "endsolid")) {
                tokens.skipLine();
                return true;
            }
            if (!equalsNoCase(t, "facet")) fail(at(path, tokens.line) + "expected 'facet' or 'endsolid', found " + quote(t));
            facet();
        }
        return false;
    }

    void run() {
        std::string_view t;
        int solids = 0;
        while (tokens.next(t)) {
            if (!equalsNoCase(t, "solid")) fail(at(path, tokens.line) + "expected 'solid', found " + quote(t));
            tokens.skipLine();
            ++solids;
            if (!solid()) {
                builder.scene.notes.push_back("STL: file ends without 'endsolid'");
                break;
            }
        }
        if (solids == 0) fail("'" + path + "': ASCII STL has no solid");
    }
};

bool startsWithSolid(std::string_view data) {
    size_t i = 0;
    while (i < data.size() && isSpace(data[i])) ++i;
    return data.size() - i >= 5 && equalsNoCase(data.substr(i, 5), "solid");
}

// Binary when the size matches 84 + 50 * count exactly, ASCII when it starts with "solid"
// (falling back to binary if that fails and the size is big enough), else binary.
void parseStl(const std::string& path, std::string_view data, Scene& scene, const SceneBudget& budget) {
    MeshBuilder builder{scene, budget};
    const uint64_t count = data.size() >= 84 ? readU32LE(reinterpret_cast<const unsigned char*>(data.data()) + 80) : 0;
    const bool exact = data.size() >= 84 && uint64_t(data.size()) == 84 + 50 * count;
    if (exact || !startsWithSolid(data)) {
        parseStlBinary(path, data, builder);
    } else {
        try {
            StlAsciiParser{path, builder, TokenReader{skipBom(data)}, {}}.run();
        } catch (const LoadError&) {
            if (count == 0 || uint64_t(data.size()) < 84 + 50 * count) throw;
            scene.mesh = TriangleMesh();
            scene.notes.assign(1, "STL: starts with 'solid' but is not ASCII; read as binary");
            parseStlBinary(path, data, builder);
        }
    }
    builder.finish();
}

// --- PLY -------------------------------------------------------------------------------------

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
    std::string name;
    bool list = false;
    PlyType countType = PlyType::UInt8;
    PlyType type = PlyType::Float32;
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLE, BinaryBE };

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    size_t dataOffset = 0;
};

bool plyTypeFromName(std::string_view name, PlyType& type) {
    static const std::pair<const char*, PlyType> kNames[] = {
        {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},   {"uint8", PlyType::UInt8},
        {"short", PlyType::Int16},   {"int16", PlyType::Int16},     {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},
        {"int", PlyType::Int32},     {"int32", PlyType::Int32},     {"uint", PlyType::UInt32},   {"uint32", PlyType::UInt32},
        {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64}, {"float64", PlyType::Float64}};
    for (const auto& [n, t] : kNames)
        if (name == n) {
            type = t;
            return true;
        }
    return false;
}

size_t plyTypeSize(PlyType t) {
    switch (t) {
        case PlyType::Int8:
        case PlyType::UInt8: return 1;
        case PlyType::Int16:
        case PlyType::UInt16: return 2;
        case PlyType::Int32:
        case PlyType::UInt32:
        case PlyType::Float32: return 4;
        default: return 8;
    }
}

bool plyIsFloat(PlyType t) { return t == PlyType::Float32 || t == PlyType::Float64; }

struct PlyHeaderParser {
    const std::string& path;
    std::string_view data;
    LineReader lines{};
    std::vector<std::string_view> tokens;
    PlyHeader header;
    bool sawFormat = false;
    std::vector<std::string>& notes;
    bool notedUnknown = false;

    PlyType type(std::string_view name) {
        PlyType t;
        if (!plyTypeFromName(name, t)) fail(at(path, lines.line) + "unknown PLY type " + quote(name));
        return t;
    }

    void element() {
        int64_t n = 0;
        if (tokens.size() != 3 || !parseInt(tokens[2], n) || n < 0) fail(at(path, lines.line) + "bad element declaration");
        if (uint64_t(n) > kMaxHeaderCount)
            fail(at(path, lines.line) + "element " + quote(tokens[1]) + " count " + std::to_string(n) + " is too large");
        header.elements.push_back({std::string(tokens[1]), uint64_t(n), {}});
    }

    void property() {
        if (header.elements.empty()) fail(at(path, lines.line) + "property before any element");
        PlyProperty p;
        if (tokens.size() == 5 && tokens[1] == "list") {
            p.list = true;
            p.countType = type(tokens[2]);
            p.type = type(tokens[3]);
            if (plyIsFloat(p.countType)) fail(at(path, lines.line) + "list count type must be an integer");
            p.name = std::string(tokens[4]);
        } else if (tokens.size() == 3 && tokens[1] != "list") {
            p.type = type(tokens[1]);
            p.name = std::string(tokens[2]);
        } else {
            fail(at(path, lines.line) + "bad property declaration");
        }
        header.elements.back().properties.push_back(p);
    }

    void format() {
        if (tokens.size() < 2) fail(at(path, lines.line) + "bad format line");
        if (tokens[1] == "ascii") header.format = PlyFormat::Ascii;
        else if (tokens[1] == "binary_little_endian") header.format = PlyFormat::BinaryLE;
        else if (tokens[1] == "binary_big_endian") header.format = PlyFormat::BinaryBE;
        else fail(at(path, lines.line) + "unknown PLY format " + quote(tokens[1]));
        sawFormat = true;
    }

    // Some exporters (old Blender) write free text in the header: noted once and skipped.
    void unknownLine(std::string_view key) {
        if (!notedUnknown) notes.push_back("PLY: ignored unknown header lines (first: " + quote(key) + ")");
        notedUnknown = true;
    }

    PlyHeader run() {
        lines.text = data;
        std::string_view line;
        if (!lines.next(line) || (splitTokens(line, tokens), tokens.size() != 1 || tokens[0] != "ply"))
            fail("cannot read '" + path + "': not a PLY file (no 'ply' magic)");
        for (;;) {
            if (!lines.next(line)) fail("'" + path + "': PLY header has no 'end_header'");
            splitTokens(line, tokens);
            if (tokens.empty()) continue;
            const std::string_view key = tokens[0];
            if (key == "comment" || key == "obj_info") continue;
            if (key == "end_header") break;
            if (key == "format") format();
            else if (key == "element") element();
            else if (key == "property") property();
            else unknownLine(key);
        }
        if (!sawFormat) fail("'" + path + "': PLY header has no format line");
        header.dataOffset = std::min(lines.pos, data.size());
        return header;
    }
};

// Reads PLY values from ASCII tokens or binary bytes, bounds-checked.
struct PlyValues {
    const std::string& path;
    PlyFormat format;
    std::string_view data;  // the body after end_header
    size_t pos = 0;
    TokenReader tokens;

    std::string where() const {
        return format == PlyFormat::Ascii ? at(path, tokens.line) : "'" + path + "' byte " + std::to_string(pos) + ": ";
    }

    double ascii(PlyType t) {
        std::string_view token;
        if (!tokens.next(token)) fail("'" + path + "': PLY data ends early");
        if (plyIsFloat(t)) {
            double v = 0.0;
            if (!parseDouble(token, v)) fail(where() + "bad number " + quote(token));
            return v;
        }
        int64_t v = 0;
        if (!parseInt(token, v)) fail(where() + "bad integer " + quote(token));
        return double(v);
    }

    double binary(PlyType t) {
        const size_t size = plyTypeSize(t);
        if (data.size() - pos < size) fail("'" + path + "': PLY data ends early (truncated binary body)");
        uint64_t bits = 0;
        for (size_t i = 0; i < size; ++i) {
            const uint64_t byte = static_cast<unsigned char>(data[pos + (format == PlyFormat::BinaryLE ? i : size - 1 - i)]);
            bits |= byte << (8 * i);
        }
        pos += size;
        switch (t) {
            case PlyType::Int8: return double(int8_t(uint8_t(bits)));
            case PlyType::UInt8: return double(uint8_t(bits));
            case PlyType::Int16: return double(int16_t(uint16_t(bits)));
            case PlyType::UInt16: return double(uint16_t(bits));
            case PlyType::Int32: return double(int32_t(uint32_t(bits)));
            case PlyType::UInt32: return double(uint32_t(bits));
            case PlyType::Float32: {
                const uint32_t b32 = uint32_t(bits);
                float f;
                std::memcpy(&f, &b32, 4);
                return double(f);
            }
            default: {
                double d;
                std::memcpy(&d, &bits, 8);
                return d;
            }
        }
    }

    double value(PlyType t) { return format == PlyFormat::Ascii ? ascii(t) : binary(t); }

    uint64_t listCount(PlyType t) {
        const double n = value(t);
        if (n < 0) fail(where() + "negative list count");
        if (n > double(kMaxPolygon)) fail(where() + "list count " + std::to_string(uint64_t(n)) + " is too large");
        return uint64_t(n);
    }

    size_t remaining() const { return format == PlyFormat::Ascii ? tokens.remaining() : data.size() - pos; }
};

struct PlyParser {
    const std::string& path;
    MeshBuilder builder;
    PlyHeader header;
    PlyValues values;
    std::vector<uint32_t> polygon;
    bool notedShort = false;

    // Smallest possible size of one element in the body: bytes (binary) or tokens*2 - 1 (ASCII).
    uint64_t minimumSize(const PlyElement& e) const {
        uint64_t size = 0;
        for (const PlyProperty& p : e.properties)
            size += header.format == PlyFormat::Ascii ? 2 : plyTypeSize(p.list ? p.countType : p.type);
        return size;
    }

    void checkCounts() {
        uint64_t total = 0;
        for (const PlyElement& e : header.elements) total = std::min(total + e.count * minimumSize(e), uint64_t(1) << 62);
        if (total > uint64_t(values.remaining()) + 1)
            fail("'" + path + "': PLY element counts exceed the file size (truncated file or bad header)");
    }

    void skipProperty(const PlyProperty& p) {
        if (!p.list) {
            values.value(p.type);
            return;
        }
        const uint64_t n = values.listCount(p.countType);
        if (header.format != PlyFormat::Ascii && uint64_t(values.remaining()) < n * plyTypeSize(p.type))
            fail("'" + path + "': PLY data ends early (truncated binary body)");
        for (uint64_t i = 0; i < n; ++i) values.value(p.type);
    }

    int coordinateSlot(const PlyProperty& p) const {
        if (p.list) return -1;
        if (p.name == "x") return 0;
        if (p.name == "y") return 1;
        if (p.name == "z") return 2;
        return -1;
    }

    void vertices(const PlyElement& e) {
        int found = 0;
        for (const PlyProperty& p : e.properties) found |= coordinateSlot(p) >= 0 ? 1 << coordinateSlot(p) : 0;
        if (found != 7) fail("'" + path + "': PLY vertex element lacks an x, y or z property");
        if (!builder.scene.mesh.positions.empty()) fail("'" + path + "': PLY file has two vertex elements");
        builder.scene.mesh.positions.reserve(size_t(e.count));
        for (uint64_t i = 0; i < e.count; ++i) {
            double c[3] = {0.0, 0.0, 0.0};
            for (const PlyProperty& p : e.properties) {
                const int slot = coordinateSlot(p);
                if (slot >= 0) c[slot] = values.value(p.type);
                else skipProperty(p);
            }
            if (!builder.addVertex(c[0], c[1], c[2])) fail(values.where() + "vertex " + std::to_string(i) + " is not finite");
        }
    }

    uint32_t faceIndex(PlyType t) {
        const double v = values.value(t);
        if (!(v >= 0.0) || v >= double(kMaxVertices) || v != std::floor(v))
            fail(values.where() + "face index " + (std::isfinite(v) ? std::to_string(int64_t(v)) : std::string("nan")) +
                 " out of range");
        return uint32_t(v);
    }

    void faceList(const PlyProperty& p) {
        const uint64_t n = values.listCount(p.countType);
        if (header.format != PlyFormat::Ascii && uint64_t(values.remaining()) < n * plyTypeSize(p.type))
            fail("'" + path + "': PLY data ends early (truncated binary body)");
        polygon.clear();
        for (uint64_t i = 0; i < n; ++i) polygon.push_back(faceIndex(p.type));
        if (n < 3) return builder.note(notedShort, "PLY: skipped faces with fewer than 3 vertices");
        builder.addFan(polygon);
    }

    void faces(const PlyElement& e) {
        const PlyProperty* list = nullptr;
        for (const PlyProperty& p : e.properties)
            if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && !list) list = &p;
        if (!list) fail("'" + path + "': PLY face element has no vertex_indices list");
        if (plyIsFloat(list->type)) fail("'" + path + "': PLY vertex_indices must be integers");
        for (uint64_t i = 0; i < e.count; ++i)
            for (const PlyProperty& p : e.properties) {
                if (&p == list) faceList(p);
                else skipProperty(p);
            }
    }

    void skipElement(const PlyElement& e) {
        for (uint64_t i = 0; i < e.count; ++i)
            for (const PlyProperty& p : e.properties) skipProperty(p);
    }

    void run() {
        checkCounts();
        for (const PlyElement& e : header.elements) {
            if (e.name == "vertex") vertices(e);
            else if (e.name == "face") faces(e);
            else skipElement(e);
        }
        const uint64_t count = builder.scene.mesh.positions.size();
        for (uint32_t index : builder.scene.mesh.indices)
            if (index >= count)
                fail("'" + path + "': face index " + std::to_string(index) + " out of range (" + std::to_string(count) +
                     " vertices)");
        builder.finish();
    }
};

void parsePly(const std::string& path, std::string_view data, Scene& scene, const SceneBudget& budget) {
    PlyHeader header = PlyHeaderParser{path, data, {}, {}, {}, false, scene.notes}.run();
    const std::string_view body = data.substr(header.dataOffset);
    PlyValues values{path, header.format, body, 0, TokenReader{body}};
    // Line numbers in ASCII bodies count from the start of the file.
    values.tokens.lineAtPos = values.tokens.line = 1 + size_t(std::count(data.begin(), data.begin() + long(header.dataOffset), '\n'));
    PlyParser{path, MeshBuilder{scene, budget}, std::move(header), std::move(values), {}}.run();
}

void rejectUtf16(const std::string& path, std::string_view data) {
    if (data.size() >= 2 && ((data[0] == '\xFE' && data[1] == '\xFF') || (data[0] == '\xFF' && data[1] == '\xFE')))
        fail("cannot read '" + path + "': UTF-16 text is not supported (save as UTF-8 or ASCII)");
}

void parseByExtension(const std::string& path, const std::string& ext, std::string_view data, Scene& scene,
                      const SceneBudget& budget) {
    if (ext == ".obj" || ext == ".off") rejectUtf16(path, data);
    if (ext == ".obj") return ObjParser{path, MeshBuilder{scene, budget}, LineReader{skipBom(data)}, {}, {}, {}}.run();
    if (ext == ".off") return OffParser{path, MeshBuilder{scene, budget}, LineReader{skipBom(data)}, {}, {}}.run();
    if (ext == ".stl") return parseStl(path, data, scene, budget);
    return parsePly(path, data, scene, budget);
}

}  // namespace

bool isMeshFileExtension(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".obj" || ext == ".off" || ext == ".stl" || ext == ".ply";
}

bool loadMeshFile(const std::string& path, Scene& scene, std::string& error, const SceneBudget& budget) {
    return guardedLoad(path, scene, error, [&](Scene& loaded) {
        if (!isMeshFileExtension(path))
            fail("cannot read '" + path + "': unsupported mesh file extension (expected .obj, .off, .stl or .ply)");
        parseByExtension(path, lowerExtension(path), readFile(path), loaded, budget);
    });
}

}  // namespace svgen
