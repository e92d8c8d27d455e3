#pragma once
// Padding and head materials: what a study file names, and the seed's presets. The study keys of
// the fields, their ranges and documentation are declared once, in material_parameters()
// (head_impact_parameters.hpp).
//
// Stresses are Cauchy, tension positive, Pa. Every model is hypoelastic with the Jaumann rate; its
// kernel is in material_model.hpp.
#include <string>
#include <string_view>
#include <vector>

namespace crushpad::fe {

enum class MaterialKind {
    Elastic,        ///< isotropic linear elastic (hypoelastic, Jaumann rate)
    J2Plastic,      ///< von Mises ("Huber-von Mises") with bilinear isotropic hardening
    CrushableFoam,  ///< LS-DYNA MAT_CRUSHABLE_FOAM (MAT_063): yield stress vs volumetric strain
    IdealPadding,   ///< constant crush stress to a lock-up strain (a crushable foam with a flat table)
    Unset,          ///< a "custom" material whose model is not given yet: validate() refuses it
};

/// A model a study can name, and its name there.
struct MaterialKindName {
    MaterialKind kind;
    std::string_view name;
};
/// Every model a study can name (all but Unset), in the order messages and docs list them: the
/// one table of names, read by to_string, material_kind_from_string, validate and the study key
/// `model` (head_impact_parameters.cpp).
const std::vector<MaterialKindName>& material_kinds();
/// The names of material_kinds() as a list for messages: "elastic, j2_plastic, ... or
/// ideal_padding" (`last` joins the last two).
std::string material_kind_list(std::string_view last = " or ");

/// "elastic", "j2_plastic", "crushable_foam", "ideal_padding" (material_kinds()); "unset".
std::string_view to_string(MaterialKind kind);
/// Inverse of to_string; Error listing the valid names otherwise.
MaterialKind material_kind_from_string(std::string_view name);

/// A material as a study file gives it. The study key of each field is in [brackets].
struct Material {
    std::string name;                     ///< for messages and reports [name]
    MaterialKind kind = MaterialKind::Elastic;  ///< [model]
    double density = 0.0;                 ///< kg/m^3, > 0 [rho]
    double youngs_modulus = 0.0;          ///< Pa, > 0, all kinds but IdealPadding [E]
    double poissons_ratio = 0.0;          ///< [0, 0.5); foams [0, 0.3], near 0 as LS-DYNA advises [nu]

    // J2Plastic
    double yield_stress = 0.0;            ///< Pa, > 0 [yield_stress]
    double tangent_modulus = 0.0;         ///< slope after yield of the bilinear curve, Pa, [0, E) [tangent_modulus]

    // CrushableFoam: yield stress Y(eps_v) by linear interpolation (constant extrapolation below
    // the first point, linear beyond the last), eps_v = 1 - V/V0.
    std::vector<double> foam_volumetric_strain = {};  ///< increasing, first 0, < 1 [foam_strain]
    std::vector<double> foam_yield_stress = {};       ///< Pa, > 0, same length >= 2, non-decreasing [foam_stress]
    double tension_cutoff = 0.0;                 ///< largest principal tension, Pa, >= 0 [tension_cutoff]

    // IdealPadding
    double crush_stress = 0.0;            ///< sigma_c, Pa, > 0 [crush_stress]
    /// Strain where crushing starts, (0, 0.1]; E = sigma_c / it [elastic_strain]. Keep it small:
    /// the crush starts at the struck face (as an ideal padding's should) only when the elastic
    /// impact stress rho c v exceeds sigma_c, i.e. elastic_strain < rho v^2 / sigma_c; and the
    /// elastic energy it stores comes back as rebound.
    double elastic_strain = 0.002;
    double lockup_strain = 0.8;           ///< volumetric strain where it locks up, [0.3, 0.95] [lockup_strain]
};

/// Checks what the material's model needs: each field it uses against its declared range, and the
/// relations between fields (a tangent modulus below E, a foam table that starts at 0 and
/// increases, a crushable foam's nu <= 0.3). Throws core::ParameterError keyed `prefix` + the
/// field's study key ("padding.layers[1]." + "nu"); `prefix` is "" for a material on its own.
void validate(const Material& material, const std::string& prefix);

/// Presets a study can name (material = "seed_rigid_foam"):
///  - "seed_rigid_foam": seed section 3.4, J2 "Huber-von Mises" E 0.5 MPa, Sy 11 kPa, nu 0.49,
///    rho 30 kg/m^3 (the seed's "kg/mm^3" is a typo), no hardening (the seed gives none).
///  - "seed_ideal_padding": seed section 3.4's ideal material. The seed gives no numbers; we take
///    rho 30 kg/m^3 and sigma_c 0.2 MPa, the stress at which a 0.0825 m sphere stopping from 11 m/s
///    within the eq. 3.4 crush (HIC 1000) would end on.
///  - "seed_head": the seed's head, elastic E 6.5 GPa, nu 0.22, rho 1150 kg/m^3.
///  - "steel": E 210 GPa, nu 0.3, rho 7850 kg/m^3 (rigid-ish impactors and backings).
Material material_preset(std::string_view name);
/// The names material_preset accepts.
std::vector<std::string> material_preset_names();

}  // namespace crushpad::fe
