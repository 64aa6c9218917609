// OBJ/OFF/STL/PLY import: a cube in every format and flavour (winding and positions checked),
// format details, hostile files (truncated, out of range, huge counts, junk, NaN) that must fail
// with a one-line error, a truncation/corruption sweep, and the assimp sample models if present.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "samples/mesh_import.h"

namespace {

using svgen::Scene;

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "svgen_meshimp_" + name; }

std::string writeFile(const std::string& name, const std::string& bytes) {
    const std::string path = tempPath(name);
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    return path;
}

// Unit cube [0,1]^3; quads counter-clockwise seen from outside.
const float kCubeVerts[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kCubeQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};

// The cube's 12 triangles as fans of the quads (0-based vertex numbers).
std::vector<std::array<int, 3>> cubeTriangles() {
    std::vector<std::array<int, 3>> tris;
    for (const auto& q : kCubeQuads) {
        tris.push_back({q[0], q[1], q[2]});
        tris.push_back({q[0], q[2], q[3]});
    }
    return tris;
}

glm::vec3 cubeVert(int i) { return {kCubeVerts[i][0], kCubeVerts[i][1], kCubeVerts[i][2]}; }

// Every triangle has positive area and faces away from the cube's centre.
void expectOutwardCube(const svgen::TriangleMesh& mesh) {
    ASSERT_EQ(mesh.triangleCount(), 12u);
    ASSERT_EQ(mesh.triangleColors.size(), 12u);
    for (const glm::vec3& c : mesh.triangleColors) EXPECT_EQ(c, glm::vec3(0.8f));
    for (uint32_t t = 0; t < 12; ++t) {
        const glm::vec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                        c = mesh.positions[mesh.indices[3 * t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        EXPECT_GT(glm::length(n), 0.5f) << "triangle " << t;
        EXPECT_GT(glm::dot(n, (a + b + c) / 3.0f - glm::vec3(0.5f)), 0.0f) << "triangle " << t << " faces inwards";
    }
    const svgen::Bounds b = mesh.bounds();
    EXPECT_EQ(b.min, glm::vec3(0.0f));
    EXPECT_EQ(b.max, glm::vec3(1.0f));
}

// Shared-vertex formats: positions exactly as written, indices exactly the fans.
void expectIndexedCube(const svgen::TriangleMesh& mesh) {
    ASSERT_EQ(mesh.positions.size(), 8u);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(mesh.positions[size_t(i)], cubeVert(i)) << "vertex " << i;
    const auto tris = cubeTriangles();
    ASSERT_EQ(mesh.indices.size(), 36u);
    for (size_t t = 0; t < 12; ++t)
        for (size_t k = 0; k < 3; ++k) EXPECT_EQ(mesh.indices[3 * t + k], uint32_t(tris[t][k])) << "triangle " << t;
    expectOutwardCube(mesh);
}

// STL: three fresh vertices per triangle, in file order.
void expectSoupCube(const svgen::TriangleMesh& mesh) {
    const auto tris = cubeTriangles();
    ASSERT_EQ(mesh.positions.size(), 36u);
    for (size_t t = 0; t < 12; ++t)
        for (size_t k = 0; k < 3; ++k) {
            EXPECT_EQ(mesh.indices[3 * t + k], uint32_t(3 * t + k));
            EXPECT_EQ(mesh.positions[3 * t + k], cubeVert(tris[t][k]));
        }
    expectOutwardCube(mesh);
}

Scene loadOk(const std::string& path) {
    Scene scene;
    std::string error;
    EXPECT_TRUE(svgen::loadMeshFile(path, scene, error)) << error;
    EXPECT_TRUE(error.empty());
    return scene;
}

std::string loadError(const std::string& path) {
    Scene scene;
    scene.notes.push_back("sentinel");
    std::string error;
    EXPECT_FALSE(svgen::loadMeshFile(path, scene, error)) << path;
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_EQ(scene.notes.size(), 1u) << "scene modified on failure";
    return error;
}

std::string loadErrorText(const std::string& name, const std::string& text) { return loadError(writeFile(name, text)); }

// --- File builders -----------------------------------------------------------------------------

std::string cubeObj() {
    std::ostringstream o;
    o << "# cube\nmtllib cube.mtl\no Cube\n";
    for (const auto& v : kCubeVerts) o << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
    o << "usemtl grey\ns off\n";
    for (const auto& q : kCubeQuads) o << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
    return o.str();
}

std::string cubeOff(const std::string& header, bool colours) {
    std::ostringstream o;
    o << header << "\n# a comment line\n";
    for (const auto& v : kCubeVerts) o << v[0] << " " << v[1] << " " << v[2] << (header == "COFF" ? " 255 0 0 255" : "") << "\n";
    for (const auto& q : kCubeQuads) {
        o << "4  " << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
        if (colours) o << " 0.5 0.25 1.0";
        o << "   # trailing comment\n";
    }
    return o.str();
}

void putU32(std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xff);
}

void putF32(std::string& s, float f, bool bigEndian = false) {
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    for (int i = 0; i < 4; ++i) s += char((bits >> (8 * (bigEndian ? 3 - i : i))) & 0xff);
}

void putI32(std::string& s, int32_t v, bool bigEndian) {
    const uint32_t bits = uint32_t(v);
    for (int i = 0; i < 4; ++i) s += char((bits >> (8 * (bigEndian ? 3 - i : i))) & 0xff);
}

std::string binaryStl(const std::string& headerText, uint32_t declared, size_t triangles) {
    std::string s = headerText;
    s.resize(80, '\0');
    putU32(s, declared);
    const auto tris = cubeTriangles();
    for (size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) putF32(s, 0.0f);  // normal
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) putF32(s, kCubeVerts[tris[t % 12][size_t(k)]][c]);
        s += std::string(2, '\0');
    }
    return s;
}

std::string asciiStlFacets(size_t from, size_t to) {
    std::ostringstream o;
    const auto tris = cubeTriangles();
    for (size_t t = from; t < to; ++t) {
        o << "  facet normal 0 0 0\n    outer loop\n";
        for (int k = 0; k < 3; ++k) {
            const float* v = kCubeVerts[tris[t][size_t(k)]];
            o << "\tvertex " << v[0] << " " << v[1] << " " << v[2] << "\r\n";
        }
        o << "    endloop\n  endfacet\n";
    }
    return o.str();
}

const char* kPlyHeaderTail =
    "comment made by hand\n"
    "element vertex 8\n"
    "property float x\n"
    "property float nx\n"
    "property double y\n"
    "property float z\n"
    "property uchar red\n"
    "property list uchar float texcoord\n"
    "element face 6\n"
    "property uchar flags\n"
    "property list uchar int vertex_indices\n"
    "element edge 1\n"
    "property int vertex1\n"
    "property int vertex2\n"
    "end_header\n";

std::string asciiPly() {
    std::ostringstream o;
    o << "ply\nformat ascii 1.0\n" << kPlyHeaderTail;
    for (const auto& v : kCubeVerts) o << v[0] << " 0.5 " << v[1] << " " << v[2] << " 200 2 0.25 0.75\n";
    for (const auto& q : kCubeQuads) o << "7 4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
    o << "0 1\n";
    return o.str();
}

std::string binaryPly(bool bigEndian) {
    std::string s = std::string("ply\r\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") + " 1.0\r\n" +
                    kPlyHeaderTail;
    for (const auto& v : kCubeVerts) {
        putF32(s, v[0], bigEndian);
        putF32(s, 0.5f, bigEndian);
        const double y = v[1];
        uint64_t bits;
        std::memcpy(&bits, &y, 8);
        for (int i = 0; i < 8; ++i) s += char((bits >> (8 * (bigEndian ? 7 - i : i))) & 0xff);
        putF32(s, v[2], bigEndian);
        s += char(200);
        s += char(1);
        putF32(s, 0.25f, bigEndian);
    }
    for (const auto& q : kCubeQuads) {
        s += char(7);
        s += char(4);
        for (int k = 0; k < 4; ++k) putI32(s, q[k], bigEndian);
    }
    putI32(s, 0, bigEndian);
    putI32(s, 1, bigEndian);
    return s;
}

// --- Cubes -------------------------------------------------------------------------------------

TEST(MeshImportExtension, RecognisesFormats) {
    EXPECT_TRUE(svgen::isMeshFileExtension("a/b/c.obj"));
    EXPECT_TRUE(svgen::isMeshFileExtension("C.OFF"));
    EXPECT_TRUE(svgen::isMeshFileExtension("x.Stl"));
    EXPECT_TRUE(svgen::isMeshFileExtension("x.ply"));
    EXPECT_FALSE(svgen::isMeshFileExtension("x.gltf"));
    EXPECT_FALSE(svgen::isMeshFileExtension("obj"));
    EXPECT_FALSE(svgen::isMeshFileExtension("x.obj.gz"));
}

TEST(MeshImportCube, Obj) { expectIndexedCube(loadOk(writeFile("cube.obj", cubeObj())).mesh); }

TEST(MeshImportCube, ObjUpperCaseExtensionCrlfTabs) {
    std::string text;
    for (char c : cubeObj()) {
        if (c == '\n') text += "\r\n";
        else text += c == ' ' ? '\t' : c;
    }
    expectIndexedCube(loadOk(writeFile("cube_crlf.OBJ", text)).mesh);
}

TEST(MeshImportCube, Off) { expectIndexedCube(loadOk(writeFile("cube.off", cubeOff("OFF\n8 6 12", true))).mesh); }

TEST(MeshImportCube, OffCountsOnHeaderLineAndCoff) {
    expectIndexedCube(loadOk(writeFile("cube_inline.off", cubeOff("OFF 8 6 0", false))).mesh);
    std::string coff = cubeOff("COFF", false);
    coff.insert(coff.find('\n') + 1, "8 6 0\n");
    expectIndexedCube(loadOk(writeFile("cube_c.off", coff)).mesh);
}

TEST(MeshImportCube, BinaryStlStartingWithSolid) {
    const Scene scene = loadOk(writeFile("cube_bin.stl", binaryStl("solid cube exported as binary", 12, 12)));
    expectSoupCube(scene.mesh);
}

TEST(MeshImportCube, BinaryStlPlainHeader) {
    expectSoupCube(loadOk(writeFile("cube_bin2.stl", binaryStl("exported by test", 12, 12))).mesh);
}

TEST(MeshImportCube, AsciiStlTwoSolids) {
    const std::string text = "solid first part\n" + asciiStlFacets(0, 5) + "endsolid first part\n" + "SOLID second\n" +
                             asciiStlFacets(5, 12) + "endsolid second\n";
    expectSoupCube(loadOk(writeFile("cube_ascii.stl", text)).mesh);
}

TEST(MeshImportCube, PlyAscii) { expectIndexedCube(loadOk(writeFile("cube_ascii.ply", asciiPly())).mesh); }
TEST(MeshImportCube, PlyBinaryLittleEndian) { expectIndexedCube(loadOk(writeFile("cube_le.ply", binaryPly(false))).mesh); }
TEST(MeshImportCube, PlyBinaryBigEndian) { expectIndexedCube(loadOk(writeFile("cube_be.ply", binaryPly(true))).mesh); }

// --- Format details ----------------------------------------------------------------------------

TEST(MeshImportObj, QuadsNegativeIndicesAndSlashForms) {
    const std::string text =
        "v 0 0 0 1.0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
        "g quad\nf -4 -3 -2 -1\n"               // relative quad -> 2 triangles
        "f 1/1/1 2/2/2 3/3/3\n"                  // i/t/n
        "f 1//1 3//2 4//3\n"                     // i//n
        "f 1/1 2/2 3/3 4/1\n"                    // i/t quad
        "v 5 5 5 0.1 0.2 0.3\nf -1 1 2\n"       // vertex colour ignored, relative to 5 vertices
        "l 1 2\nl 2 3\np 1\n";
    const Scene scene = loadOk(writeFile("details.obj", text));
    const std::vector<uint32_t> expected = {0, 1, 2, 0, 2, 3, 0, 1, 2, 0, 2, 3, 0, 1, 2, 0, 2, 3, 4, 0, 1};
    EXPECT_EQ(scene.mesh.indices, expected);
    ASSERT_EQ(scene.mesh.positions.size(), 5u);
    EXPECT_EQ(scene.mesh.positions[4], glm::vec3(5.0f));
    int lineNotes = 0, pointNotes = 0;
    for (const std::string& n : scene.notes) {
        lineNotes += n.find("'l'") != std::string::npos;
        pointNotes += n.find("'p'") != std::string::npos;
    }
    EXPECT_EQ(lineNotes, 1);
    EXPECT_EQ(pointNotes, 1);
}

TEST(MeshImportObj, PentagonFan) {
    const Scene scene = loadOk(writeFile("penta.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n"));
    EXPECT_EQ(scene.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(MeshImportObj, FacesBeforeVerticesAndUtf8Bom) {
    const Scene scene = loadOk(writeFile("forward.obj", "\xEF\xBB\xBF" "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"));
    EXPECT_EQ(scene.mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
    const std::string e = loadErrorText("forward_bad.obj", "f 1 2 4\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    EXPECT_NE(e.find("line 1: face index 4 out of range"), std::string::npos) << e;
    EXPECT_NE(loadErrorText("utf16.obj", std::string("\xFF\xFEv\0 \0", 6)).find("UTF-16"), std::string::npos);
}

TEST(MeshImportStl, AsciiQuadFacetIsFanned) {
    const Scene scene = loadOk(writeFile("quad.stl", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                                     "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid q"));
    EXPECT_EQ(scene.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(MeshImportOff, SkipsDegenerateFacesWithNote) {
    const Scene scene = loadOk(writeFile("degenerate.off", "OFF\n3 3 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n3 0 1 2 9 9 9\n0\n"));
    EXPECT_EQ(scene.mesh.triangleCount(), 1u);
    EXPECT_FALSE(scene.notes.empty());
}

TEST(MeshImportStl, TriangleCountOnlyFromData) {
    // Extra bytes after the declared triangles are tolerated with a note.
    std::string bytes = binaryStl("bin", 12, 12) + "junk";
    const Scene scene = loadOk(writeFile("trailing.stl", bytes));
    EXPECT_EQ(scene.mesh.triangleCount(), 12u);
    EXPECT_FALSE(scene.notes.empty());
}

// --- Scene budget ----------------------------------------------------------------------------

std::string budgetError(const std::string& path, const svgen::SceneBudget& budget) {
    Scene scene;
    std::string error;
    EXPECT_FALSE(svgen::loadMeshFile(path, scene, error, budget)) << path;
    EXPECT_EQ(scene.mesh.triangleCount(), 0u);
    return error;
}

TEST(MeshImportBudget, TrianglesAndBytes) {
    const std::string path = writeFile("budget.obj", cubeObj());
    svgen::SceneBudget budget;
    budget.maxTriangles = 11;
    EXPECT_EQ(budgetError(path, budget), "mesh file has at least 12 triangles, over the budget of 11 (--max-triangles raises it)");
    budget.maxTriangles = 12;
    budget.maxBytes = svgen::sceneBytes(8, 12) - 1;
    EXPECT_EQ(budgetError(path, budget), "mesh file has at least 384 bytes (8 vertices at 12 bytes, 12 triangles at 24 "
                                         "bytes), over the budget of 383 bytes (--max-scene-mb raises it)");
    budget.maxBytes = svgen::sceneBytes(8, 12);
    Scene scene;
    std::string error;
    EXPECT_TRUE(svgen::loadMeshFile(path, scene, error, budget)) << error;
}

TEST(MeshImportBudget, BinaryStlIsCheckedBeforeReading) {
    svgen::SceneBudget budget;
    budget.maxTriangles = 11;
    EXPECT_EQ(budgetError(writeFile("budget.stl", binaryStl("budget", 12, 12)), budget),
              "binary STL declares 12 triangles, over the budget of 11 (--max-triangles raises it)");
}

TEST(MeshImportBudget, NotesComeWithTheError) {
    const std::string error = loadErrorText("no_faces.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
    EXPECT_NE(error.find("; note: "), std::string::npos) << error;
}

// --- Hostile input ---------------------------------------------------------------------------

TEST(MeshImportHostile, MissingAndUnsupported) {
    EXPECT_NE(loadError(tempPath("does_not_exist.obj")).find("cannot read"), std::string::npos);
    EXPECT_NE(loadErrorText("x.txt", "v 0 0 0\n").find("unsupported"), std::string::npos);
    loadErrorText("empty.obj", "");
    loadErrorText("empty.off", "");
    loadErrorText("empty.stl", "");
    loadErrorText("empty.ply", "");
}

TEST(MeshImportHostile, ObjErrors) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    std::string e = loadErrorText("range.obj", tri + "\n\nf 1 2 9\n");
    EXPECT_NE(e.find("line 6"), std::string::npos) << e;
    EXPECT_NE(e.find("face index 9 out of range"), std::string::npos) << e;
    e = loadErrorText("zero.obj", tri + "f 0 1 2\n");
    EXPECT_NE(e.find("line 4"), std::string::npos) << e;
    e = loadErrorText("neg.obj", tri + "f -1 -2 -4\n");
    EXPECT_NE(e.find("out of range"), std::string::npos) << e;
    loadErrorText("huge.obj", tri + "f 1 2 99999999999999999999999\n");
    loadErrorText("word.obj", "v 0 zero 0\n" + tri + "f 1 2 3\n");
    loadErrorText("junkidx.obj", tri + "f 1 2 3x\n");
    loadErrorText("junkslash.obj", tri + "f 1/a 2 3\n");
    loadErrorText("short.obj", "v 0 0\nf 1 1 1\n");
    e = loadErrorText("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_NE(e.find("line 1"), std::string::npos) << e;
    loadErrorText("inf.obj", "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(loadErrorText("nofaces.obj", tri), "scene has no triangles");
}

TEST(MeshImportHostile, OffErrors) {
    loadErrorText("trunc.off", "OFF\n8 6 0\n0 0 0\n1 0 0\n");
    loadErrorText("truncfaces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    loadErrorText("hugecount.off", "OFF\n4000000000 1 0\n0 0 0\n");
    loadErrorText("bigcount.off", "OFF\n60000000 60000000 0\n0 0 0\n");
    loadErrorText("negcount.off", "OFF\n-3 1 0\n");
    const std::string e = loadErrorText("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    EXPECT_NE(e.find("line 6: face index 3 out of range"), std::string::npos) << e;
    loadErrorText("listlen.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000 0 1 2\n");
    loadErrorText("word.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
    loadErrorText("nan.off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n");
    loadErrorText("header.off", "OFX\n3 1 0\n");
    loadErrorText("4off.off", "4OFF\n3 1 0\n");
    EXPECT_EQ(loadErrorText("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "scene has no triangles");
}

TEST(MeshImportHostile, StlErrors) {
    std::string e = loadErrorText("trunc.stl", binaryStl("bin", 1000, 10));
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
    loadErrorText("hugecount.stl", binaryStl("bin", 0xFFFFFFFFu, 2));
    loadErrorText("solidtrunc.stl", binaryStl("solid x", 1000, 10));
    loadErrorText("short.stl", "abc");
    EXPECT_EQ(loadErrorText("zero.stl", binaryStl("bin", 0, 0)), "scene has no triangles");
    const std::string head = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n";
    e = loadErrorText("asciitrunc.stl", head);
    loadErrorText("asciiword.stl", head + "vertex 0 one 0\nendloop\nendfacet\nendsolid\n");
    e = loadErrorText("asciinan.stl", head + "vertex 0 nan 0\nendloop\nendfacet\nendsolid\n");
    EXPECT_NE(e.find("line 6"), std::string::npos) << e;
    loadErrorText("ascii2.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n");
    loadErrorText("asciijunk.stl", "solid s\nbanana\nendsolid\n");
    EXPECT_EQ(loadErrorText("asciiempty.stl", "solid empty\nendsolid empty\n"), "scene has no triangles");
}

TEST(MeshImportHostile, PlyErrors) {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    loadErrorText("range.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    loadErrorText("negidx.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n");
    loadErrorText("trunc.ply", head + "0 0 0\n1 0 0\n");
    loadErrorText("nan.ply", head + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
    loadErrorText("word.ply", head + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n");
    loadErrorText("floatidx.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n");
    loadErrorText("noheaderend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
    loadErrorText("nomagic.ply", "plx\nformat ascii 1.0\nend_header\n");
    loadErrorText("badtype.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n");
    loadErrorText("noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n");
    loadErrorText("badformat.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n");
    loadErrorText("hugecount.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                                   "property float y\nproperty float z\nend_header\n");
    loadErrorText("bigcount.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 60000000\nproperty float x\n"
                                  "property float y\nproperty float z\nend_header\n0000");
    // Binary: a list declaring 255 indices with 3 present.
    std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < 9; ++i) putF32(bin, i == 3 || i == 7 ? 1.0f : 0.0f);
    std::string good = bin;
    good += char(3);
    for (int i = 0; i < 3; ++i) putI32(good, i, false);
    EXPECT_EQ(loadOk(writeFile("binok.ply", good)).mesh.triangleCount(), 1u);
    bin += char(255);
    for (int i = 0; i < 3; ++i) putI32(bin, i, false);
    loadErrorText("binlist.ply", bin);
    loadErrorText("bintrunc.ply", good.substr(0, good.size() - 2));
    EXPECT_EQ(loadErrorText("noface.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                          "property float z\nend_header\n0 0 0\n"),
              "scene has no triangles");
}

// Every prefix of each cube file and many random corruptions either load or fail cleanly.
TEST(MeshImportHostile, TruncationAndCorruptionSweep) {
    const std::vector<std::pair<std::string, std::string>> files = {
        {"sweep.obj", cubeObj()},
        {"sweep.off", cubeOff("OFF\n8 6 0", true)},
        {"sweep_bin.stl", binaryStl("solid binary", 12, 12)},
        {"sweep_ascii.stl", "solid a\n" + asciiStlFacets(0, 12) + "endsolid a\n"},
        {"sweep_ascii.ply", asciiPly()},
        {"sweep_le.ply", binaryPly(false)},
        {"sweep_be.ply", binaryPly(true)},
    };
    std::mt19937 rng(1234);
    for (const auto& [name, bytes] : files) {
        const size_t step = std::max<size_t>(1, bytes.size() / 97);
        for (size_t len = 0; len < bytes.size(); len += step) {
            Scene scene;
            std::string error;
            if (!svgen::loadMeshFile(writeFile(name, bytes.substr(0, len)), scene, error)) {
                EXPECT_FALSE(error.empty()) << name << " len " << len;
                EXPECT_EQ(error.find('\n'), std::string::npos) << error;
            } else {
                EXPECT_GT(scene.mesh.triangleCount(), 0u);
            }
        }
        for (int trial = 0; trial < 150; ++trial) {
            std::string mutated = bytes;
            for (int k = 0; k < 3; ++k) mutated[rng() % mutated.size()] = char(rng() & 0xff);
            Scene scene;
            std::string error;
            if (svgen::loadMeshFile(writeFile(name, mutated), scene, error)) {
                for (uint32_t i : scene.mesh.indices) ASSERT_LT(i, scene.mesh.positions.size()) << name;
                for (const glm::vec3& p : scene.mesh.positions) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z)) << name;
                EXPECT_EQ(scene.mesh.triangleColors.size(), scene.mesh.triangleCount());
            } else {
                EXPECT_FALSE(error.empty());
                EXPECT_EQ(error.find('\n'), std::string::npos) << error;
            }
        }
    }
}

// --- Real files --------------------------------------------------------------------------------

uint32_t loadReal(const std::string& path) {
    if (!std::filesystem::exists(path)) return 0;
    Scene scene;
    std::string error;
    EXPECT_TRUE(svgen::loadMeshFile(path, scene, error)) << error;
    const svgen::Bounds b = scene.mesh.bounds();
    EXPECT_FALSE(b.empty()) << path;
    EXPECT_TRUE(std::isfinite(b.min.x + b.min.y + b.min.z + b.max.x + b.max.y + b.max.z)) << path;
    for (uint32_t i : scene.mesh.indices) EXPECT_LT(i, scene.mesh.positions.size());
    EXPECT_EQ(scene.mesh.triangleColors.size(), scene.mesh.triangleCount());
    std::cout << "[ info ] " << path << ": " << scene.mesh.triangleCount() << " triangles, " << scene.mesh.positions.size()
              << " vertices\n";
    return scene.mesh.triangleCount();
}

const std::string kAssimp = "/usr/share/assimp/models/";

#define SKIP_IF_ABSENT(p) \
    if (!std::filesystem::exists(p)) GTEST_SKIP() << p << " not installed"

TEST(MeshImportReal, WusonOff) {
    SKIP_IF_ABSENT(kAssimp + "OFF/Wuson.off");
    EXPECT_GT(loadReal(kAssimp + "OFF/Wuson.off"), 3000u);
}

TEST(MeshImportReal, SpiderObj) {
    SKIP_IF_ABSENT(kAssimp + "OBJ/spider.obj");
    EXPECT_GT(loadReal(kAssimp + "OBJ/spider.obj"), 0u);
}

TEST(MeshImportReal, SpiderStlBinaryMatchesAscii) {
    SKIP_IF_ABSENT(kAssimp + "STL/Spider_binary.stl");
    SKIP_IF_ABSENT(kAssimp + "STL/Spider_ascii.stl");
    const uint32_t binary = loadReal(kAssimp + "STL/Spider_binary.stl");
    EXPECT_GT(binary, 0u);
    EXPECT_EQ(binary, loadReal(kAssimp + "STL/Spider_ascii.stl"));
}

TEST(MeshImportReal, SphereWithHoleStl) {
    SKIP_IF_ABSENT(kAssimp + "STL/sphereWithHole.stl");
    EXPECT_GT(loadReal(kAssimp + "STL/sphereWithHole.stl"), 0u);
}

TEST(MeshImportReal, WusonPly) {
    SKIP_IF_ABSENT(kAssimp + "PLY/Wuson.ply");
    EXPECT_GT(loadReal(kAssimp + "PLY/Wuson.ply"), 3000u);
}

}  // namespace
