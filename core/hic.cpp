// HIC, exact over all sample pairs, without trying every pair.
//
// With V the cumulative trapezoid integral of a (g s), the criterion of the pair (i, j), i < j, is
//   f(i, j) = D^2.5 / L^1.5,  D = V_j - V_i (> 0, else the pair scores 0),  L = t_j - t_i.
// Both algorithms below evaluate candidates with the same pair_hic() on the same V, so the value
// they return is the one the brute force returns for that pair, bit for bit.
//
// Unlimited window (hull sweep). For a fixed start i, the set {P : f(i, P) < c} of points
// P = (t, V) right of P_i is {V < V_i + c^0.4 (t - t_i)^0.6}, the region below a concave curve:
// convex. So if every vertex of the upper convex hull of the later points scores below c, every
// later point does: the best end point is an upper-hull vertex. Sweeping i from the end, the hull
// of {P_i, ..., P_n-1} is kept on a stack (monotone chain, O(n) pushes and pops in all). Pushing
// P_i pops exactly the vertices under the segment from P_i to the tangent vertex T; those lie on
// or below the chord P_i T, nearer than T, so they score no more than T, and the scan starts at T.
// Along the hull V rises from T to its peak and falls after it (a concave chain); beyond the
// peak both D and L only get worse, so the candidates are the vertices from T to the peak. They
// are searched by branch and bound over hull positions: a block of consecutive vertices scores at
// most (V of its farthest vertex - V_i)^2.5 / (t of its nearest - t_i)^1.5; a block whose bound
// cannot beat the incumbent is dropped, the others are halved (O(log n) deep). A start is skipped when
// (max_{m > i} V_m - V_i) (max_{m >= i} a_m)^1.5 (the integral bounded, times the mean bounded
// by the largest sample) cannot beat the incumbent; the incumbent is seeded by trying the 8 starts
// of largest bound against every end (O(n) each) before the sweep.
//
// Capped window (bounded scan). Starts are taken in decreasing order of the bound
// (max V over the window - V_i) (max a over the window)^1.5 (sliding maxima, monotone deques),
// so a strong incumbent comes first and the loop stops at the first start that cannot beat it.
// For each start the ends are scanned outwards until (max V over the window - V_i)^2.5 / L^1.5,
// which decreases with L, falls below the incumbent. Worst case O(n * samples per window).
//
// Comparisons are made on D^5 against best^2 L^3 (no pow in the inner loops); a bound only
// prunes when it is below the incumbent by a relative margin of 1e-12, far above round-off, so
// pruning never discards a pair that rounding would have let win.
#include "core/hic.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace crushpad::core {
namespace {

// Pruning margin: a bound prunes only when bound <= best * (1 - kMargin) (on squared values).
constexpr double kMargin = 1e-12;
// Window lengths are compared with a relative tolerance so that a 36 ms window of 0.1 ms samples
// holds 360 steps despite the round-off in t_j - t_i.
constexpr double kWindowTolerance = 1e-9;
// Starts tried against every end before the hull sweep, for a strong first incumbent.
constexpr std::size_t kSeedStarts = 8;

double pair_hic(double d, double l) { return d * d * std::sqrt(d) / (l * std::sqrt(l)); }

// True when a pair with integral d and length l may score more than best (cheap, no pow).
bool may_beat(double d, double l, double best) {
    if (d <= 0.0) return false;
    const double d2 = d * d;
    return d2 * d2 * d > best * best * l * l * l * (1.0 - kMargin);
}

void validate(const double* t, const double* a, std::size_t n, double max_window) {
    if (n < 2) {
        throw Error("hic: needs at least 2 samples, got " + std::to_string(n));
    }
    if (!(max_window > 0.0)) {  // also refuses NaN
        std::ostringstream os;
        os << "hic: max_window must be > 0 s (or unlimited), got " << max_window;
        throw Error(os.str());
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(t[k]) || !std::isfinite(a[k])) {
            std::ostringstream os;
            os << "hic: sample " << k << " is not finite (t = " << t[k] << " s, a = " << a[k]
               << " g)";
            throw Error(os.str());
        }
        if (k > 0 && !(t[k] > t[k - 1])) {
            std::ostringstream os;
            os << "hic: times must increase strictly; t[" << k << "] = " << t[k] << " s after t["
               << k - 1 << "] = " << t[k - 1] << " s";
            throw Error(os.str());
        }
    }
}

std::vector<double> cumulative_integral(const double* t, const double* a, std::size_t n) {
    std::vector<double> v(n);
    v[0] = 0.0;
    for (std::size_t k = 1; k < n; ++k) v[k] = v[k - 1] + 0.5 * (a[k - 1] + a[k]) * (t[k] - t[k - 1]);
    return v;
}

struct Incumbent {
    double value = 0.0;
    std::size_t i = 0, j = 0;
    // Ties go to the smallest (i, j), as in the brute force's loop order.
    void offer(double f, std::size_t ci, std::size_t cj) {
        if (f > value || (f == value && f > 0.0 && (ci < i || (ci == i && cj < j)))) {
            value = f;
            i = ci;
            j = cj;
        }
    }
};

HicResult to_result(const Incumbent& best, const double* t) {
    HicResult r;
    r.hic = best.value;
    r.t1 = t[best.i];
    r.t2 = t[best.j];
    return r;
}

// Branch and bound over the hull positions [lo, hi] of the end points of start i, where V grows
// as the position falls: every vertex in the range scores at most
// (V at lo - V_i)^2.5 / (t at hi - t_i)^1.5. Blocks that cannot beat the incumbent are dropped,
// the others halved (nearer half first); depth log2 of the hull size.
void search_hull(const std::vector<std::size_t>& hull, const double* t, const std::vector<double>& v,
                 std::size_t i, std::size_t lo, std::size_t hi, Incumbent& best) {
    if (!may_beat(v[hull[lo]] - v[i], t[hull[hi]] - t[i], best.value)) return;
    if (hi - lo < 8) {
        for (std::size_t p = hi + 1; p-- > lo;) {
            const std::size_t k = hull[p];
            const double d = v[k] - v[i], l = t[k] - t[i];
            if (may_beat(d, l, best.value)) best.offer(pair_hic(d, l), i, k);
        }
        return;
    }
    const std::size_t mid = lo + (hi - lo) / 2;
    search_hull(hull, t, v, i, mid + 1, hi, best);
    search_hull(hull, t, v, i, lo, mid, best);
}

HicResult hic_unlimited(const double* t, const double* a, std::size_t n) {
    const std::vector<double> v = cumulative_integral(t, a, n);
    std::vector<double> suffix_max_v(n), suffix_max_a(n);
    suffix_max_v[n - 1] = v[n - 1];
    suffix_max_a[n - 1] = a[n - 1];
    for (std::size_t k = n - 1; k-- > 0;) {
        suffix_max_v[k] = std::max(v[k], suffix_max_v[k + 1]);
        suffix_max_a[k] = std::max(a[k], suffix_max_a[k + 1]);
    }

    auto start_bound = [&](std::size_t i) {
        const double d_max = suffix_max_v[i + 1] - v[i];
        const double a_max = suffix_max_a[i];
        return d_max > 0.0 && a_max > 0.0 ? d_max * a_max * std::sqrt(a_max) : 0.0;
    };

    // A first incumbent from the starts of largest bound, each tried against every end (the
    // sweep runs from the end of the record, where the incumbent would otherwise start weak).
    Incumbent best;
    std::vector<std::size_t> starts(n - 1);
    std::iota(starts.begin(), starts.end(), std::size_t{0});
    const std::size_t tried = std::min<std::size_t>(kSeedStarts, starts.size());
    std::partial_sort(starts.begin(), starts.begin() + static_cast<std::ptrdiff_t>(tried), starts.end(),
                      [&](std::size_t x, std::size_t y) {
                          const double bx = start_bound(x), by = start_bound(y);
                          return bx > by || (bx == by && x < y);
                      });
    for (std::size_t s = 0; s < tried; ++s) {
        const std::size_t i = starts[s];
        for (std::size_t j = i + 1; j < n; ++j) {
            const double d = v[j] - v[i], l = t[j] - t[i];
            if (may_beat(d, l, best.value)) best.offer(pair_hic(d, l), i, j);
        }
    }

    std::vector<std::size_t> hull;  // upper hull of {P_i, ..., P_n-1}; back() is the nearest
    hull.reserve(n);
    for (std::size_t i = n; i-- > 0;) {
        // Push P_i: pop vertices on or under the segment from P_i to the one after them.
        while (hull.size() >= 2) {
            const std::size_t b = hull[hull.size() - 1], c = hull[hull.size() - 2];
            const double cross = (v[b] - v[i]) * (t[c] - t[i]) - (v[c] - v[i]) * (t[b] - t[i]);
            if (cross > 0.0) break;
            hull.pop_back();
        }
        hull.push_back(i);
        if (i == n - 1) continue;

        const double bound = start_bound(i);
        if (bound <= 0.0 || bound <= best.value * (1.0 - kMargin)) continue;

        // Hull positions: 0 is the last sample, hull.size() - 1 is P_i, hull.size() - 2 the
        // tangent vertex. V rises from the tangent to the peak and falls after it; beyond the
        // peak both D and L get worse, so only positions [peak, tangent] can hold the best end.
        const std::size_t tangent = hull.size() - 2;
        std::size_t lo = 0, hi = tangent;  // first position p with V[p] >= V[p + 1]
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            if (v[hull[mid]] >= v[hull[mid + 1]]) hi = mid; else lo = mid + 1;
        }
        search_hull(hull, t, v, i, lo, tangent, best);
    }
    return to_result(best, t);
}

// Maximum of values[lo_k .. hi_k] (inclusive) for ranges whose ends never decrease with k.
class SlidingMax {
public:
    explicit SlidingMax(const std::vector<double>& values) : values_(values) {}
    double max(std::size_t lo, std::size_t hi) {
        while (next_ <= hi) {
            while (!window_.empty() && values_[window_.back()] <= values_[next_]) window_.pop_back();
            window_.push_back(next_++);
        }
        while (window_.front() < lo) window_.pop_front();
        return values_[window_.front()];
    }

private:
    const std::vector<double>& values_;
    std::deque<std::size_t> window_;
    std::size_t next_ = 0;
};

HicResult hic_windowed(const double* t, const double* a, std::size_t n, double max_window) {
    const std::vector<double> v = cumulative_integral(t, a, n);
    const double w = max_window * (1.0 + kWindowTolerance);
    const std::vector<double> a_values(a, a + n);

    // end[i]: the last sample within the window of a start at i.
    std::vector<std::size_t> end(n);
    std::vector<double> d_cap(n), start_bound(n, 0.0);
    SlidingMax max_v(v), max_a(a_values);
    std::size_t e = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        e = std::max(e, i);
        while (e + 1 < n && t[e + 1] - t[i] <= w) ++e;
        end[i] = e;
        if (e == i) continue;  // no sample within the window
        d_cap[i] = max_v.max(i + 1, e) - v[i];
        const double a_cap = max_a.max(i, e);
        if (d_cap[i] > 0.0 && a_cap > 0.0) start_bound[i] = d_cap[i] * a_cap * std::sqrt(a_cap);
    }

    std::vector<std::size_t> order;
    order.reserve(n);
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (start_bound[i] > 0.0) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return start_bound[x] > start_bound[y] || (start_bound[x] == start_bound[y] && x < y);
    });

    Incumbent best;
    for (const std::size_t i : order) {
        if (start_bound[i] <= best.value * (1.0 - kMargin)) break;
        for (std::size_t j = i + 1; j <= end[i]; ++j) {
            const double l = t[j] - t[i];
            if (!may_beat(d_cap[i], l, best.value)) break;
            const double d = v[j] - v[i];
            if (may_beat(d, l, best.value)) best.offer(pair_hic(d, l), i, j);
        }
    }
    return to_result(best, t);
}

}  // namespace

HicResult hic(const double* t, const double* a, std::size_t n, double max_window) {
    validate(t, a, n, max_window);
    if (max_window * (1.0 + kWindowTolerance) >= t[n - 1] - t[0]) return hic_unlimited(t, a, n);
    return hic_windowed(t, a, n, max_window);
}

HicResult hic(const TimeSeries& acceleration_g, double max_window) {
    if (acceleration_g.unit != "g") {
        throw Error("hic: channel '" + acceleration_g.name + "' is in '" + acceleration_g.unit +
                    "'; HIC needs acceleration in g (convert with scaled(1/9.80665, \"g\"))");
    }
    if (acceleration_g.t.size() != acceleration_g.y.size()) {
        throw Error("hic: channel '" + acceleration_g.name + "' has " +
                    std::to_string(acceleration_g.t.size()) + " times but " +
                    std::to_string(acceleration_g.y.size()) + " values");
    }
    return hic(acceleration_g.t.data(), acceleration_g.y.data(), acceleration_g.size(), max_window);
}

double hic_derivative(const TimeSeries& a, const std::vector<double>& da, const HicResult& r) {
    if (da.size() != a.size()) throw Error("hic_derivative: " + std::to_string(da.size()) + " derivatives for " +
                                           std::to_string(a.size()) + " samples of '" + a.name + "'");
    if (!(r.hic > 0.0) || !(r.t2 > r.t1)) return 0.0;
    double d = 0.0, dd = 0.0;
    for (std::size_t k = 0; k + 1 < a.size(); ++k) {
        if (a.t[k] < r.t1 || a.t[k + 1] > r.t2) continue;
        const double h = a.t[k + 1] - a.t[k];
        d += 0.5 * h * (a.y[k] + a.y[k + 1]);
        dd += 0.5 * h * (da[k] + da[k + 1]);
    }
    const double l = r.t2 - r.t1;
    return 2.5 * std::pow(d, 1.5) / std::pow(l, 1.5) * dd;
}

HicResult hic_brute_force(const double* t, const double* a, std::size_t n, double max_window) {
    validate(t, a, n, max_window);
    const std::vector<double> v = cumulative_integral(t, a, n);
    const double w = max_window * (1.0 + kWindowTolerance);
    Incumbent best;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        for (std::size_t j = i + 1; j < n && t[j] - t[i] <= w; ++j) {
            const double d = v[j] - v[i];
            if (d > 0.0) best.offer(pair_hic(d, t[j] - t[i]), i, j);
        }
    }
    return to_result(best, t);
}

double gsi(const TimeSeries& acceleration_g) {
    if (acceleration_g.unit != "g") {
        throw Error("gsi: channel '" + acceleration_g.name + "' is in '" + acceleration_g.unit +
                    "'; GSI needs acceleration in g");
    }
    require_channel_samples(acceleration_g, "gsi");
    const auto& t = acceleration_g.t;
    const auto& a = acceleration_g.y;
    double sum = 0.0;
    double previous = std::pow(std::abs(a[0]), 2.5);
    for (std::size_t k = 1; k < a.size(); ++k) {
        if (!(t[k] > t[k - 1])) {
            throw Error("gsi: times of '" + acceleration_g.name + "' must increase strictly (sample " +
                        std::to_string(k) + ")");
        }
        const double current = std::pow(std::abs(a[k]), 2.5);
        sum += 0.5 * (previous + current) * (t[k] - t[k - 1]);
        previous = current;
    }
    return sum;
}

}  // namespace crushpad::core
