#include "fe_head/material.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/parameters.hpp"
#include "fe_head/head_impact_parameters.hpp"

namespace crushpad::fe {

namespace {

std::string num(double v) { return core::message_number(v); }

// A field the material's model uses: against its declaration in material_parameters().
void check_field(const std::string& prefix, const char* key, double value) {
    const std::string problem = material_parameters().info(key).value_problem(value);
    if (!problem.empty()) throw core::ParameterError(prefix + key, problem);
}

[[noreturn]] void refuse(const std::string& prefix, const char* key, const std::string& problem) {
    throw core::ParameterError(prefix + key, problem);
}

}  // namespace

const std::vector<MaterialKindName>& material_kinds() {
    static const std::vector<MaterialKindName> kinds = {
        {MaterialKind::Elastic, "elastic"},
        {MaterialKind::J2Plastic, "j2_plastic"},
        {MaterialKind::CrushableFoam, "crushable_foam"},
        {MaterialKind::IdealPadding, "ideal_padding"},
    };
    return kinds;
}

std::string material_kind_list(std::string_view last) {
    const auto& kinds = material_kinds();
    std::string out;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (i > 0) out += i + 1 == kinds.size() ? std::string(last) : std::string(", ");
        out += kinds[i].name;
    }
    return out;
}

std::string_view to_string(MaterialKind kind) {
    for (const auto& k : material_kinds())
        if (k.kind == kind) return k.name;
    return kind == MaterialKind::Unset ? "unset" : "?";
}

MaterialKind material_kind_from_string(std::string_view name) {
    for (const auto& k : material_kinds())
        if (k.name == name) return k.kind;
    throw Error("material kind \"" + std::string(name) + "\" is not known: use " + material_kind_list());
}

void validate(const Material& m, const std::string& prefix) {
    if (m.kind == MaterialKind::Unset)
        refuse(prefix, "model", "a custom material needs model = " + material_kind_list());
    check_field(prefix, "rho", m.density);
    if (m.kind != MaterialKind::IdealPadding) {
        check_field(prefix, "E", m.youngs_modulus);
        check_field(prefix, "nu", m.poissons_ratio);
    }
    switch (m.kind) {
        case MaterialKind::Elastic:
        case MaterialKind::Unset: break;
        case MaterialKind::J2Plastic:
            check_field(prefix, "yield_stress", m.yield_stress);
            check_field(prefix, "tangent_modulus", m.tangent_modulus);
            if (!(m.tangent_modulus < m.youngs_modulus))
                refuse(prefix, "tangent_modulus", num(m.tangent_modulus) + " Pa is not valid: the tangent modulus must be in [0, E) (E = " +
                                                      num(m.youngs_modulus) + " Pa)");
            break;
        case MaterialKind::CrushableFoam: {
            if (m.poissons_ratio > 0.3)
                refuse(prefix, "nu", num(m.poissons_ratio) + " is not valid: a crushable foam's Poisson's ratio must be in [0, 0.3] "
                                     "(near 0: its yield surface acts on each principal stress alone)");
            const auto& e = m.foam_volumetric_strain;
            const auto& s = m.foam_yield_stress;
            const core::ParameterInfo& table = material_parameters().info("foam_strain");
            if (e.size() < table.min_items || e.size() > table.max_items)
                refuse(prefix, "foam_strain", std::to_string(e.size()) + " points are not valid: the yield table needs 2 to 32 points");
            if (s.size() != e.size())
                refuse(prefix, "foam_stress", std::to_string(s.size()) + " points are not valid: the stress column needs as many points as "
                                              "foam_strain (" + std::to_string(e.size()) + ")");
            if (e[0] != 0.0) refuse(prefix, "foam_strain", "item 1 = " + num(e[0]) + " is not valid: the table must start at strain 0");
            for (std::size_t i = 0; i < e.size(); ++i) {
                const std::string item = "item " + std::to_string(i + 1) + ": ";
                try {
                    check_field(prefix, "foam_strain", e[i]);
                    check_field(prefix, "foam_stress", s[i]);
                } catch (const core::ParameterError& err) {
                    throw core::ParameterError(err.key(), item + err.problem());
                }
                if (i > 0 && !(e[i] > e[i - 1]))
                    refuse(prefix, "foam_strain", item + num(e[i]) + " is not valid: strains must increase (previous " +
                                                      num(e[i - 1]) + ")");
                if (i > 0 && !(s[i] >= s[i - 1]))
                    refuse(prefix, "foam_stress", item + num(s[i]) + " Pa is not valid: yield stresses must not decrease (previous " +
                                                      num(s[i - 1]) + ")");
            }
            check_field(prefix, "tension_cutoff", m.tension_cutoff);
            break;
        }
        case MaterialKind::IdealPadding:
            check_field(prefix, "crush_stress", m.crush_stress);
            check_field(prefix, "elastic_strain", m.elastic_strain);
            check_field(prefix, "lockup_strain", m.lockup_strain);
            break;
    }
}

namespace {

// The presets, one a row: the seed's foam, padding and head, and a steel for rigid parts.
const std::vector<Material>& material_presets() {
    static const std::vector<Material> presets = {
        {.name = "seed_rigid_foam", .kind = MaterialKind::J2Plastic, .density = 30.0, .youngs_modulus = 0.5e6,
         .poissons_ratio = 0.49, .yield_stress = 11.0e3, .tangent_modulus = 0.0},
        {.name = "seed_ideal_padding", .kind = MaterialKind::IdealPadding, .density = 30.0, .crush_stress = 0.2e6,
         .elastic_strain = 0.002, .lockup_strain = 0.8},
        {.name = "seed_head", .kind = MaterialKind::Elastic, .density = 1150.0, .youngs_modulus = 6.5e9, .poissons_ratio = 0.22},
        {.name = "steel", .kind = MaterialKind::Elastic, .density = 7850.0, .youngs_modulus = 210e9, .poissons_ratio = 0.3},
    };
    return presets;
}

}  // namespace

Material material_preset(std::string_view name) {
    for (const Material& m : material_presets())
        if (m.name == name) return m;
    throw Error("material preset \"" + std::string(name) + "\" is not known: use one of " +
                core::name_list(material_preset_names()) + ", or give the material's kind and parameters");
}

std::vector<std::string> material_preset_names() {
    std::vector<std::string> names;
    for (const Material& m : material_presets()) names.push_back(m.name);
    return names;
}

}  // namespace crushpad::fe
