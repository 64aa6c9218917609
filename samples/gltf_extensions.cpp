// The extension table and the notes and errors it gives.
//
// Design: one static table, searched linearly (it has a few dozen rows). An extension changes
// geometry when it changes which triangles are drawn or where; those svgen does not implement
// are Noted, so a file that uses one renders with a note naming what svgen drew instead, and a
// file that requires one is refused. Appearance-only rows exist so that requiring them is not an
// error and using them gives no note. Anything not in the table is unknown: refused when
// required, noted when only used.
#include "gltf_extensions.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <set>

namespace svgen::gltf {

namespace {
using T = ExtensionTreatment;
}

const std::vector<ExtensionRule>& extensionTable() {
    static const std::vector<ExtensionRule> table = {
        // Geometry svgen reads.
        {"KHR_mesh_quantization", T::Implemented, "integer POSITION, morph-target and instance attributes"},
        {"EXT_meshopt_compression", T::Implemented, "decoded with meshoptimizer 0.18; fallback buffers need no data"},
        {"KHR_meshopt_compression", T::Implemented,
         "what meshoptimizer 0.18 decodes (vertex codec version 0, index codecs 0 and 1); other versions are refused by name"},
        {"KHR_draco_mesh_compression", T::Implemented, "decoded with Draco 1.5"},
        {"EXT_mesh_gpu_instancing", T::Implemented, "every instance drawn, baked into the triangle soup"},
        {"KHR_lights_punctual", T::Implemented, "point, spot and directional lights"},
        // Geometry svgen does not implement: noted when used, refused when required.
        {"KHR_node_visibility", T::Noted, "every node drawn"},
        {"MSFT_lod", T::Noted, "the full-detail level drawn"},
        {"KHR_animation_pointer", T::Noted, "pointer channels not played"},
        {"EXT_mesh_manifold", T::Noted, "the primitives drawn as written"},
        {"KHR_gaussian_splatting", T::Noted, "splats not drawn"},
        {"KHR_physics_rigid_bodies", T::Noted, "the rest pose drawn; no simulation"},
        // Appearance only: silent.
        {"KHR_texture_transform", T::Appearance, ""},
        {"KHR_texture_basisu", T::Appearance, ""},
        {"EXT_texture_webp", T::Appearance, ""},
        {"EXT_texture_avif", T::Appearance, ""},
        {"MSFT_texture_dds", T::Appearance, ""},
        {"KHR_materials_unlit", T::Appearance, ""},
        {"KHR_materials_emissive_strength", T::Appearance, ""},
        {"KHR_materials_clearcoat", T::Appearance, ""},
        {"KHR_materials_transmission", T::Appearance, ""},
        {"KHR_materials_volume", T::Appearance, ""},
        {"KHR_materials_ior", T::Appearance, ""},
        {"KHR_materials_specular", T::Appearance, ""},
        {"KHR_materials_sheen", T::Appearance, ""},
        {"KHR_materials_iridescence", T::Appearance, ""},
        {"KHR_materials_anisotropy", T::Appearance, ""},
        {"KHR_materials_dispersion", T::Appearance, ""},
        {"KHR_materials_diffuse_transmission", T::Appearance, ""},
        {"KHR_materials_variants", T::Appearance, ""},
        {"KHR_materials_pbrSpecularGlossiness", T::Appearance, ""},
        {"EXT_lights_image_based", T::Appearance, ""},
        {"KHR_xmp_json_ld", T::Appearance, ""},
    };
    return table;
}

const ExtensionRule* findExtension(const std::string& name) {
    for (const ExtensionRule& rule : extensionTable())
        if (name == rule.name) return &rule;
    return nullptr;
}

std::vector<std::string> unsupportedRequired(const std::vector<std::string>& required) {
    std::set<std::string> seen;
    std::vector<std::string> out;
    for (const std::string& e : required) {
        const ExtensionRule* rule = findExtension(e);
        if ((!rule || rule->treatment == T::Noted) && seen.insert(e).second) out.push_back(e);
    }
    return out;
}

std::vector<std::string> usedExtensionNotes(const std::vector<std::string>& used) {
    std::set<std::string> seen;
    std::vector<std::string> out;
    for (const std::string& e : used) {
        if (!seen.insert(e).second) continue;
        const ExtensionRule* rule = findExtension(e);
        if (!rule) out.push_back("extension " + e + ": not known to svgen; ignored");
        else if (rule->treatment == T::Noted)
            out.push_back("extension " + e + ": not implemented; " + rule->what);
    }
    return out;
}

std::string alphaModeNote(const tinygltf::Model& model, const std::vector<int>& drawnMaterials) {
    std::set<int> seen;
    uint64_t count = 0;
    for (int m : drawnMaterials) {
        if (m < 0 || size_t(m) >= model.materials.size() || !seen.insert(m).second) continue;
        const std::string& mode = model.materials[size_t(m)].alphaMode;
        if (mode == "MASK" || mode == "BLEND") ++count;
    }
    if (count == 0) return "";
    return std::to_string(count) + (count == 1 ? " material has" : " materials have") +
           " alphaMode MASK or BLEND; shadow volumes cast them as solid";
}

}  // namespace svgen::gltf
