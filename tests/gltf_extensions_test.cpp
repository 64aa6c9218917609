// The loader's extension table (samples/gltf_extensions.h), one file per row: a Noted row gives
// its note when used and an error when required; Implemented and appearance rows stay silent and
// may be required; an unknown extension is noted when used and refused when required; alphaMode
// MASK and BLEND get one note.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>

#include "gltf_encode_util.h"
#include "samples/gltf_extensions.h"
#include "samples/scene.h"

namespace {

using svgen::gltf::ExtensionTreatment;

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "svgen_ext_" + name + ".gltf"; }

bool mentions(const std::vector<std::string>& notes, const std::string& text) {
    return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

TEST(GltfExtensions, EveryRowUsedAndRequired) {
    for (const svgen::gltf::ExtensionRule& row : svgen::gltf::extensionTable()) {
        SCOPED_TRACE(row.name);
        const std::string used = tempPath(std::string("used_") + row.name);
        gltf_encode::writeWithExtensions(used, row.name, "");
        svgen::Scene scene;
        std::string error;
        ASSERT_TRUE(svgen::loadGltf(used, scene, error)) << error;
        EXPECT_EQ(scene.mesh.triangleCount(), 1u);
        if (row.treatment == ExtensionTreatment::Noted) {
            EXPECT_TRUE(mentions(scene.notes, std::string("extension ") + row.name + ": not implemented; " + row.what));
        } else {
            EXPECT_FALSE(mentions(scene.notes, row.name)) << "implemented and appearance-only extensions are silent";
        }
        const std::string required = tempPath(std::string("required_") + row.name);
        gltf_encode::writeWithExtensions(required, "", row.name);
        svgen::Scene strict;
        const bool loaded = svgen::loadGltf(required, strict, error);
        if (row.treatment == ExtensionTreatment::Noted) {
            EXPECT_FALSE(loaded);
            EXPECT_NE(error.find(std::string("requires extension ") + row.name + ", not supported"), std::string::npos) << error;
        } else {
            EXPECT_TRUE(loaded) << error;
        }
    }
}

TEST(GltfExtensions, UnknownExtensionIsNotedWhenUsedAndRefusedWhenRequired) {
    const std::string used = tempPath("unknown_used");
    gltf_encode::writeWithExtensions(used, "EXT_made_up_geometry", "");
    svgen::Scene scene;
    std::string error;
    ASSERT_TRUE(svgen::loadGltf(used, scene, error)) << error;
    EXPECT_TRUE(mentions(scene.notes, "extension EXT_made_up_geometry: not known to svgen; ignored"));
    const std::string required = tempPath("unknown_required");
    gltf_encode::writeWithExtensions(required, "", "EXT_made_up_geometry");
    EXPECT_FALSE(svgen::loadGltf(required, scene, error));
    EXPECT_NE(error.find("requires extension EXT_made_up_geometry, not supported"), std::string::npos) << error;
}

TEST(GltfExtensions, AlphaMaskAndBlendGetOneNote) {
    for (const char* mode : {"MASK", "BLEND", "OPAQUE"}) {
        SCOPED_TRACE(mode);
        const std::string path = tempPath(std::string("alpha_") + mode);
        gltf_encode::writeWithExtensions(path, "", "", mode);
        svgen::Scene scene;
        std::string error;
        ASSERT_TRUE(svgen::loadGltf(path, scene, error)) << error;
        EXPECT_EQ(mentions(scene.notes, "1 material has alphaMode MASK or BLEND; shadow volumes cast them as solid"),
                  std::string(mode) != "OPAQUE");
    }
}

// docs/gltf.md's list is the loader's table: the same rows, treatments and texts, in order.
TEST(GltfExtensions, DocsListTheLoadersTable) {
    std::ifstream docs(std::string(SVGEN_SOURCE_DIR) + "/docs/gltf.md");
    ASSERT_TRUE(docs) << "docs/gltf.md";
    std::vector<std::string> rows;
    for (std::string line; std::getline(docs, line);)
        if (line.rfind("| `", 0) == 0) rows.push_back(line);
    const auto& table = svgen::gltf::extensionTable();
    ASSERT_EQ(rows.size(), table.size());
    const std::map<ExtensionTreatment, std::string> words = {
        {ExtensionTreatment::Implemented, "implemented"}, {ExtensionTreatment::Noted, "noted"}, {ExtensionTreatment::Appearance, "appearance"}};
    for (size_t i = 0; i < rows.size(); ++i) {
        const std::string what = table[i].what;
        const std::string expected =
            std::string("| `") + table[i].name + "` | " + words.at(table[i].treatment) + " | " + (what.empty() ? "|" : what + " |");
        EXPECT_EQ(rows[i], expected);
    }
}

}  // namespace
