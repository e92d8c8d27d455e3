#pragma once
// Candidate search of node-to-surface contact: which master faces each slave node may touch.
// A candidate is a face whose axis-aligned bounding box, grown by `margin` on every side,
// contains the node. The bucket search bins the grown boxes into a uniform grid whose cell is
// at least the largest grown box, so each box overlaps at most 2 x 2 x 2 cells and each node
// looks into its own cell only: O(faces + nodes) work and memory, against O(faces x nodes) for
// the brute force (kept for the tests, which check that both find the same pairs).
#include <array>
#include <cstdint>
#include <vector>

namespace crushpad::fe {

using Face = std::array<std::int32_t, 4>;

/// Candidate faces of each slave in CSR form: the candidates of slave s are
/// face[begin[s] .. begin[s+1]), ascending face indices.
struct ContactCandidates {
    std::vector<std::int32_t> begin;
    std::vector<std::int32_t> face;
};

/// Reusable grid: build() keeps its arrays' capacity, so rebuilding inside the time loop stops
/// allocating after the first few builds.
class BucketSearch {
public:
    /// Candidates of `slaves` (node indices) among `faces` at the coordinates x, y, z; a slave
    /// that is a node of a face is never its candidate. margin >= 0 (m).
    void build(const double* x, const double* y, const double* z,
               const std::vector<std::int32_t>& slaves, const std::vector<Face>& faces,
               double margin, ContactCandidates& out);

private:
    std::vector<double> box_;               // 6 per face: grown min x, y, z, max x, y, z
    std::vector<std::int32_t> cell_begin_;  // CSR cell -> faces
    std::vector<std::int32_t> cell_face_;
    std::vector<std::int32_t> cursor_;     // fill position per cell
};

/// The same pairs by testing every slave against every face (for tests).
void brute_force_candidates(const double* x, const double* y, const double* z,
                            const std::vector<std::int32_t>& slaves,
                            const std::vector<Face>& faces, double margin,
                            ContactCandidates& out);

}  // namespace crushpad::fe
