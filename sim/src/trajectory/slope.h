// The slope of a sampled series at one of its samples, shared by the interpolator's
// Hermite velocities and the derived attitude. It is the derivative of the parabola
// through three neighbouring samples: centred inside, one-sided (still through three
// samples) at the ends, so the error is O(h²) everywhere, on uneven steps too. Two
// samples give the chord slope; one gives 0.
#pragma once

#include <cstddef>
#include <vector>

namespace skylit::sim::traj {

template <class T>
T parabolaSlope(const std::vector<T>& v, const std::vector<double>& t, std::size_t i) {
    const std::size_t n = v.size();
    if (n < 2) return T{};
    if (n == 2) return (v[1] - v[0]) / (t[1] - t[0]);
    // The three samples used: i in the middle, or the first/last three.
    std::size_t a = i == 0 ? 0 : (i == n - 1 ? n - 3 : i - 1);
    double t0 = t[a], t1 = t[a + 1], t2 = t[a + 2], x = t[i];
    // Derivatives of the Lagrange basis polynomials at x.
    double l0 = ((x - t1) + (x - t2)) / ((t0 - t1) * (t0 - t2));
    double l1 = ((x - t0) + (x - t2)) / ((t1 - t0) * (t1 - t2));
    double l2 = ((x - t0) + (x - t1)) / ((t2 - t0) * (t2 - t1));
    return v[a] * l0 + v[a + 1] * l1 + v[a + 2] * l2;
}

}  // namespace skylit::sim::traj
