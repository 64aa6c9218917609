// The glTF loader's one table of extensions (issue 27: no silent partial render). Every
// extension svgen knows has a row saying what svgen does with it; docs/gltf.md lists the same
// rows. The loader asks the table about extensionsRequired (before tinygltf parses) and about
// extensionsUsed (after), and notes materials that shadow volumes cannot honour.
#pragma once
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace svgen::gltf {

enum class ExtensionTreatment {
    Implemented,  // svgen reads it: the geometry drawn is what the file describes
    Appearance,   // changes only how surfaces look (materials, textures): silent, never an error
    Noted,        // changes what is drawn or where, svgen does not implement it: a note when
                  // used, an error when required
};

struct ExtensionRule {
    const char* name;
    ExtensionTreatment treatment;
    const char* what;  // Implemented: what svgen reads; Noted: what svgen does instead
};

// The table, in the order docs/gltf.md lists it.
const std::vector<ExtensionRule>& extensionTable();

// The row of the extension, or null when svgen does not know it.
const ExtensionRule* findExtension(const std::string& name);

// Required extensions that svgen cannot honour (unknown ones and Noted rows), in file order,
// each once.
std::vector<std::string> unsupportedRequired(const std::vector<std::string>& required);

// Notes for extensionsUsed: Noted rows ("extension X: ... (svgen does not implement it)") and
// unknown ones ("extension X: not known to svgen; ignored").
std::vector<std::string> usedExtensionNotes(const std::vector<std::string>& used);

// One note when materials with alphaMode MASK or BLEND are drawn, naming how many; "" when none.
std::string alphaModeNote(const tinygltf::Model& model, const std::vector<int>& drawnMaterials);

}  // namespace svgen::gltf
