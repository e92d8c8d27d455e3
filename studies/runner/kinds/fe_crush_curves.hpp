#pragma once
// FE minimum-crush curves for the crush_chart kind: for each padding material (a head_impact
// model study), each HIC limit and each impact velocity, the least padding thickness whose FE run
// keeps HIC at the limit, by a bracketing root search over thickness (doe::find_roots: Brent,
// the searches in parallel). Every FE run is appended at once to a cache table, so a rerun of
// the study repeats no run (the searches are deterministic) and a killed one loses none.
#include <filesystem>
#include <string>
#include <vector>

#include "doe/root_search.hpp"
#include "studies/runner/schema/schema.hpp"

namespace crushpad::studies {

struct FeCrushSpec {
    struct Material {
        std::string name;
        std::filesystem::path model;  ///< a head_impact study file
    };
    struct Limit {
        std::string name;
        double hic = 1000.0;
    };
    std::vector<Material> materials;
    std::vector<Limit> limits;
    std::vector<double> velocities;  ///< m/s
    std::string thickness_key = "padding.layers[1].thickness";
    std::string velocity_key = "headform.velocity";
    std::string response = "hic";   ///< hic, hic36 or hic15 of the run
    double thickness_min = 0.005, thickness_max = 0.6;  ///< m: the search never leaves these
    double hic_tolerance = 0.02;     ///< stop when |HIC - limit| <= this x limit
    double thickness_tolerance = 0.5e-3;  ///< m
    double gravity = 9.80665;        ///< of the ideal crush that starts each bracket
    std::filesystem::path cache;     ///< the run table (CSV); empty: none
    int threads = 0;                 ///< searches at once; 0: every core
};

struct FeCrushCurve {
    std::string material, limit;
    double hic = 0.0;
    std::vector<double> velocity;          ///< m/s
    std::vector<doe::RootResult> points;   ///< per velocity: x = thickness (m), value = HIC there
    std::vector<double> ideal_crush;       ///< seed eq. 3.4 at the same velocity, m
};

struct FeCrushResult {
    std::vector<FeCrushCurve> curves;  ///< material-major, then limit
    int runs = 0;         ///< FE runs made in this call
    int reused = 0;       ///< taken from the cache
    int failed = 0;       ///< runs that failed (the padding crushed flat), counted as HIC 1e7
    int invalid = 0;      ///< points whose run is invalid: reported as not converged, with why
    double wall_time = 0.0;
};

/// Checks the model files and keys (Error naming what is wrong) without running anything.
void check_fe_crush(const FeCrushSpec& spec);

/// Runs the searches. A run that bottomed out counts as too thin (HIC 1e7), and a point whose own
/// run is invalid (core::Quality) is not converged, its message saying why. A converged point has HIC within hic_tolerance of the limit or, where HIC
/// jumps across the limit within thickness_tolerance, is the thinnest evaluated thickness at and
/// above which every evaluated thickness passes (value: its HIC). A run that fails (an inverted element: the
/// padding crushed flat) counts as HIC 1e7, i.e. too thin. A search that cannot bracket the
/// limit (HIC above it at thickness_max, or below it at thickness_min) ends with converged =
/// false and says which.
FeCrushResult compute_fe_crush_curves(const FeCrushSpec& spec);

}  // namespace crushpad::studies
