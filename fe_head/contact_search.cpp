#include "fe_head/contact_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crushpad::fe {

namespace {

void grown_box(const double* x, const double* y, const double* z, const Face& f, double margin,
               double* box) {
    const double* c[3] = {x, y, z};
    for (int d = 0; d < 3; ++d) {
        double lo = c[d][f[0]], hi = lo;
        for (int k = 1; k < 4; ++k) {
            lo = std::min(lo, c[d][f[static_cast<std::size_t>(k)]]);
            hi = std::max(hi, c[d][f[static_cast<std::size_t>(k)]]);
        }
        box[d] = lo - margin;
        box[3 + d] = hi + margin;
    }
}

bool inside(const double* box, double px, double py, double pz) {
    return px >= box[0] && py >= box[1] && pz >= box[2] && px <= box[3] && py <= box[4] &&
           pz <= box[5];
}

bool on_face(const Face& f, std::int32_t node) {
    return f[0] == node || f[1] == node || f[2] == node || f[3] == node;
}

}  // namespace

void BucketSearch::build(const double* x, const double* y, const double* z,
                         const std::vector<std::int32_t>& slaves, const std::vector<Face>& faces,
                         double margin, ContactCandidates& out) {
    const std::size_t nf = faces.size();
    out.begin.assign(slaves.size() + 1, 0);
    out.face.clear();
    if (nf == 0) return;
    box_.resize(6 * nf);
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf}, cell = 0.0;
    for (std::size_t f = 0; f < nf; ++f) {
        double* b = &box_[6 * f];
        grown_box(x, y, z, faces[f], margin, b);
        for (int d = 0; d < 3; ++d) {
            lo[d] = std::min(lo[d], b[d]);
            hi[d] = std::max(hi[d], b[3 + d]);
            cell = std::max(cell, b[3 + d] - b[d]);
        }
    }
    // Cells at least as large as the largest grown box, and no more cells than 8 per face (a
    // sparse surface in a large box would otherwise fill memory with empty cells).
    int dims[3];
    for (;;) {
        double cells = 1.0;
        for (int d = 0; d < 3; ++d) {
            dims[d] = std::max(1, static_cast<int>((hi[d] - lo[d]) / cell));
            cells *= dims[d];
        }
        if (cells <= 8.0 * static_cast<double>(nf) + 64.0) break;
        cell *= 1.5;
    }
    auto cell_of = [&](int d, double v) {
        const int i = static_cast<int>((v - lo[d]) / cell);
        return std::clamp(i, 0, dims[d] - 1);
    };
    const std::size_t ncell = static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
                              static_cast<std::size_t>(dims[2]);
    // Counting sort of (cell, face) pairs, faces ascending within a cell.
    cell_begin_.assign(ncell + 1, 0);
    auto for_cells = [&](std::size_t f, auto visit) {
        const double* b = &box_[6 * f];
        int i0[3], i1[3];
        for (int d = 0; d < 3; ++d) {
            i0[d] = cell_of(d, b[d]);
            i1[d] = cell_of(d, b[3 + d]);
        }
        for (int k = i0[2]; k <= i1[2]; ++k)
            for (int j = i0[1]; j <= i1[1]; ++j)
                for (int i = i0[0]; i <= i1[0]; ++i)
                    visit(static_cast<std::size_t>(i) +
                          static_cast<std::size_t>(dims[0]) *
                              (static_cast<std::size_t>(j) + static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(k)));
    };
    for (std::size_t f = 0; f < nf; ++f) for_cells(f, [&](std::size_t c) { ++cell_begin_[c + 1]; });
    for (std::size_t c = 0; c < ncell; ++c) cell_begin_[c + 1] += cell_begin_[c];
    cell_face_.resize(static_cast<std::size_t>(cell_begin_[ncell]));
    cursor_.assign(cell_begin_.begin(), cell_begin_.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
        for_cells(f, [&](std::size_t c) {
            cell_face_[static_cast<std::size_t>(cursor_[c]++)] = static_cast<std::int32_t>(f);
        });
    for (std::size_t s = 0; s < slaves.size(); ++s) {
        const auto n = static_cast<std::size_t>(slaves[s]);
        const double px = x[n], py = y[n], pz = z[n];
        bool in_grid = true;
        for (int d = 0; d < 3; ++d) {
            const double v = d == 0 ? px : d == 1 ? py : pz;
            in_grid = in_grid && v >= lo[d] && v <= hi[d];
        }
        if (in_grid) {
            const std::size_t c = static_cast<std::size_t>(cell_of(0, px)) +
                                  static_cast<std::size_t>(dims[0]) *
                                      (static_cast<std::size_t>(cell_of(1, py)) +
                                       static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(cell_of(2, pz)));
            for (auto k = cell_begin_[c]; k < cell_begin_[c + 1]; ++k) {
                const auto f = static_cast<std::size_t>(cell_face_[static_cast<std::size_t>(k)]);
                if (inside(&box_[6 * f], px, py, pz) && !on_face(faces[f], slaves[s]))
                    out.face.push_back(static_cast<std::int32_t>(f));
            }
        }
        out.begin[s + 1] = static_cast<std::int32_t>(out.face.size());
    }
}

void brute_force_candidates(const double* x, const double* y, const double* z,
                            const std::vector<std::int32_t>& slaves,
                            const std::vector<Face>& faces, double margin,
                            ContactCandidates& out) {
    out.begin.assign(slaves.size() + 1, 0);
    out.face.clear();
    for (std::size_t s = 0; s < slaves.size(); ++s) {
        const auto n = static_cast<std::size_t>(slaves[s]);
        for (std::size_t f = 0; f < faces.size(); ++f) {
            double box[6];
            grown_box(x, y, z, faces[f], margin, box);
            if (inside(box, x[n], y[n], z[n]) && !on_face(faces[f], slaves[s]))
                out.face.push_back(static_cast<std::int32_t>(f));
        }
        out.begin[s + 1] = static_cast<std::int32_t>(out.face.size());
    }
}

}  // namespace crushpad::fe
