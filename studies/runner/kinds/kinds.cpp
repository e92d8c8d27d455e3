#include "studies/runner/kinds/kinds.hpp"

namespace crushpad::studies {

const std::vector<StudyKind>& study_kinds() {
    static const std::vector<StudyKind> kinds = {
        calibrate_kind(),
        crush_chart_kind(),
        doe_kind(),
        head_impact_kind(),
        mesh_convergence_kind(),
        optimize_kind(),
        pendulum_rig_kind(),
        seat_sled_kind(),
        seat_structure_kind(),
        sled_kind(),
    };
    return kinds;
}

const StudyKind* find_kind(std::string_view name) {
    for (const StudyKind& k : study_kinds())
        if (k.name == name) return &k;
    return nullptr;
}

}  // namespace crushpad::studies
