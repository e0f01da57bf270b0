// Interpolation between the samples of one object: cubic Hermite position and slerped
// attitude by default; the tangent-space Hermite attitude, five-point slopes and the
// de-quantisation of sample times as options. See sim/trajectory_interp.h for the methods,
// the gap policy and the accuracy.
#include "sim/trajectory_interp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/check.h"
#include "base/error.h"
#include "trajectory/slope.h"

namespace skylit::sim {

glm::dquat slerpShortest(const glm::dquat& a, const glm::dquat& bIn, double u) {
    glm::dquat b = bIn;
    double c = glm::dot(a, b);
    if (c < 0.0) {
        b = -b;
        c = -c;
    }
    if (c > 1.0 - 5e-13) return glm::normalize(a * (1.0 - u) + b * u);
    double theta = std::acos(std::min(c, 1.0));
    double s = std::sin(theta);
    return a * (std::sin((1.0 - u) * theta) / s) + b * (std::sin(u * theta) / s);
}

HermitePoint hermite(const glm::dvec3& p0, const glm::dvec3& v0, const glm::dvec3& p1, const glm::dvec3& v1, double hS,
                     double u) {
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d01 = -6 * u2 + 6 * u, d11 = 3 * u2 - 2 * u;
    return {p0 * h00 + v0 * (hS * h10) + p1 * h01 + v1 * (hS * h11), (p0 * d00 + p1 * d01) / hS + v0 * d10 + v1 * d11};
}

glm::dvec3 rotationVectorFromQuat(const glm::dquat& qIn) {
    const glm::dquat q = qIn.w < 0.0 ? -qIn : qIn;  // the short way: angle in [0, π]
    const glm::dvec3 v(q.x, q.y, q.z);
    const double s = glm::length(v);
    // angle = 2 atan2(s, w); r = angle · v / s, with the series 2/w (1 - s²/(3w²)) below 1e-8.
    if (s < 1e-8) return v * (2.0 / q.w);
    return v * (2.0 * std::atan2(s, q.w) / s);
}

glm::dquat quatFromRotationVector(const glm::dvec3& r) {
    const double theta = glm::length(r);
    // sin(θ/2)/θ = 1/2 - θ²/48 + ...: the series below 1e-6 rad is exact to 1e-25.
    const double k = theta < 1e-6 ? 0.5 - theta * theta / 48.0 : std::sin(0.5 * theta) / theta;
    return glm::dquat(std::cos(0.5 * theta), r.x * k, r.y * k, r.z * k);
}

namespace {

// J_r⁻¹(φ) · x, the inverse right Jacobian of SO(3): if R(t) = R_a · Exp(φ(t)) turns at body
// rate ω, then dφ/dt = J_r⁻¹(φ) ω. J_r⁻¹ = I + ½[φ]× + (1/θ² − (1+cos θ)/(2θ sin θ))[φ]×²
// (Chirikjian, Stochastic Models, Information Theory and Lie Groups, vol. 2, 2012, §10.6).
// The coefficient's series 1/12 + θ²/720 is used below 1e-4 rad (error < 1e-19). Domain:
// θ < π (the sign-continuous quaternions of one interval never reach a half turn apart
// for the recordings here; near π the coefficient grows without bound).
glm::dvec3 inverseRightJacobian(const glm::dvec3& phi, const glm::dvec3& x) {
    const double theta = glm::length(phi);
    const double c = theta < 1e-4 ? 1.0 / 12.0 + theta * theta / 720.0
                                  : 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
    const glm::dvec3 px = glm::cross(phi, x);
    return x + 0.5 * px + c * glm::cross(phi, px);
}

// The slope at sample i of the polynomial through `points` consecutive samples around it
// (centred where the segment allows, else against its end): O(h^(points-1)) on smooth data,
// on uneven steps too. Fewer samples than points: all of them (one sample: 0).
template <class T>
T lagrangeSlope(const std::vector<T>& v, const std::vector<double>& t, std::size_t i, std::size_t points) {
    const std::size_t n = v.size();
    if (n < 2) return T{};
    const std::size_t m = std::min(points, n);
    std::size_t a = i >= m / 2 ? i - m / 2 : 0;
    a = std::min(a, n - m);
    const double x = t[i];
    T out{};
    for (std::size_t j = a; j < a + m; ++j) {
        // d/dx of the Lagrange basis l_j at x.
        double dl = 0.0;
        for (std::size_t b = a; b < a + m; ++b) {
            if (b == j) continue;
            double term = 1.0 / (t[j] - t[b]);
            for (std::size_t e = a; e < a + m; ++e)
                if (e != j && e != b) term *= (x - t[e]) / (t[j] - t[e]);
            dl += term;
        }
        out += v[j] * dl;
    }
    return out;
}

}  // namespace

std::int64_t sampleTimeQuantumNs(const std::vector<std::int64_t>& timesNs) {
    for (std::int64_t q : {std::int64_t{100'000'000}, std::int64_t{10'000'000}, std::int64_t{1'000'000}}) {
        bool all = true;
        for (std::int64_t t : timesNs) all = all && (t - timesNs.front()) % q == 0;
        if (all) return q;
    }
    return 0;
}

std::vector<double> dequantiseSampleTimes(const std::vector<glm::dvec3>& p, const std::vector<double>& t,
                                          const std::vector<bool>& breaks) {
    const std::size_t n = t.size();
    SKYLIT_CHECK(p.size() == n && breaks.size() == n);
    std::vector<std::int64_t> ns(n);
    for (std::size_t i = 0; i < n; ++i) ns[i] = std::llround((t[i] - t[0]) * 1e9);
    const std::int64_t quantum = sampleTimeQuantumNs(ns);
    std::vector<double> tau = t;
    if (quantum == 0 || n < 5) return tau;
    const double bound = 0.45 * static_cast<double>(quantum) * 1e-9;
    // Segment index per sample, so that no window crosses a break.
    std::vector<std::size_t> seg(n, 0);
    for (std::size_t i = 1; i < n; ++i) seg[i] = seg[i - 1] + (breaks[i] ? 1 : 0);
    // Damped Jacobi. Undamped, the sample-to-sample (alternating) error is multiplied by
    // -5/3 each pass (the four-point cubic weighs the neighbours -1/6, 2/3, 2/3, -1/6) and
    // grows; with the step scaled by 3/8 every error pattern shrinks or stays, the
    // alternating one vanishing in one pass. What stays is a smooth warp of the times,
    // which the positions cannot see (it reads as a smoothly different speed) and which
    // does not matter for interpolation.
    constexpr double kRelax = 3.0 / 8.0;
    std::vector<double> next = tau;
    for (int pass = 0; pass < 30; ++pass) {
        for (std::size_t i = 2; i + 2 < n; ++i) {
            next[i] = tau[i];
            if (seg[i - 2] != seg[i + 2]) continue;
            const std::size_t idx[4] = {i - 2, i - 1, i + 1, i + 2};
            // The cubic through the four neighbours at their current times, and its slope, at tau[i].
            glm::dvec3 c(0.0), dc(0.0);
            const double x = tau[i];
            for (int a = 0; a < 4; ++a) {
                double l = 1.0, dl = 0.0;
                for (int b = 0; b < 4; ++b) {
                    if (b == a) continue;
                    const double den = tau[idx[a]] - tau[idx[b]];
                    double term = 1.0 / den;
                    for (int e = 0; e < 4; ++e)
                        if (e != a && e != b) term *= (x - tau[idx[e]]) / (tau[idx[a]] - tau[idx[e]]);
                    dl += term;
                    l *= (x - tau[idx[b]]) / den;
                }
                c += p[idx[a]] * l;
                dc += p[idx[a]] * dl;
            }
            const double speed2 = glm::dot(dc, dc);
            if (speed2 < 1.0) continue;  // below 1 m/s the time is not observable
            const double shift = glm::dot(p[i] - c, dc) / speed2;
            next[i] = std::clamp(tau[i] + kRelax * shift, t[i] - bound, t[i] + bound);
        }
        std::swap(tau, next);
    }
    return tau;
}

TrajectoryInterpolator::TrajectoryInterpolator(const TrajectoryObject& object, GapPolicy gaps)
    : TrajectoryInterpolator(object, TrajectoryInterpOptions{.gaps = gaps}) {}

TrajectoryInterpolator::TrajectoryInterpolator(const TrajectoryObject& object, const TrajectoryInterpOptions& options)
    : samples_(object.samples), gaps_(options.gaps), attitude_(options.attitude) {
    if (options.slopePoints != 3 && options.slopePoints != 5)
        // Built with append: GCC 12's -Wrestrict misfires on chains of operator+ (see base/error.h).
        throw InputError(
            std::string("slopePoints ").append(std::to_string(options.slopePoints)).append(": expected 3 or 5"));
    SKYLIT_CHECK(!samples_.empty());
    const std::size_t n = samples_.size();
    nodes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const TrajectorySample& s = samples_[i];
        if (i > 0) SKYLIT_CHECK(s.t > samples_[i - 1].t);
        Node& nd = nodes_[i];
        nd.t = s.t;
        nd.p = ecefFromGeodetic({s.latDeg, s.lonDeg, s.heightM});
        nd.hasAttitude = s.attitude != AttitudeSource::None;
        nd.q = nd.hasAttitude ? ecefFromBodyQuat({s.latDeg, s.lonDeg, s.heightM}, {s.headingDeg, s.pitchDeg, s.rollDeg})
                              : glm::dquat(1, 0, 0, 0);
        nd.breakBefore = i > 0 && s.segmentBreakBefore;
        nd.altRef = s.altRef;
        // Sign continuity: each quaternion on the same hemisphere as the one before it.
        if (i > 0 && !nd.breakBefore && glm::dot(nodes_[i - 1].q, nd.q) < 0.0) nd.q = -nd.q;
    }
    if (options.dequantiseTimes && n >= 5) {
        std::vector<glm::dvec3> p(n);
        std::vector<double> t(n);
        std::vector<bool> breaks(n);
        for (std::size_t i = 0; i < n; ++i) {
            p[i] = nodes_[i].p;
            t[i] = nodes_[i].t.secondsSince(nodes_[0].t);
            breaks[i] = nodes_[i].breakBefore;
        }
        const std::vector<double> tau = dequantiseSampleTimes(p, t, breaks);
        for (std::size_t i = 0; i < n; ++i) nodes_[i].t = nodes_[0].t.plusSeconds(tau[i]);
        for (std::size_t i = 1; i < n; ++i) SKYLIT_CHECK(nodes_[i].t > nodes_[i - 1].t);
    }
    // Velocities: three-point parabola slopes within each segment (O(h²), also at the
    // segment ends); a gap is never differenced across. Body rates the same way, on the
    // log-map of each sample's neighbours seen from the sample (r = 0 at the sample).
    std::size_t first = 0;
    std::vector<glm::dvec3> p, r;
    std::vector<double> t;
    for (std::size_t i = 1; i <= n; ++i) {
        if (i < n && !nodes_[i].breakBefore) continue;
        p.clear();
        t.clear();
        for (std::size_t j = first; j < i; ++j) {
            p.push_back(nodes_[j].p);
            t.push_back(nodes_[j].t.secondsSince(nodes_[first].t));
        }
        for (std::size_t j = first; j < i; ++j)
            nodes_[j].v = options.slopePoints == 3 ? traj::parabolaSlope(p, t, j - first)
                                                   : lagrangeSlope(p, t, j - first, options.slopePoints);
        if (attitude_ == AttitudeInterp::TangentHermite) {
            r.resize(p.size());
            for (std::size_t j = first; j < i; ++j) {
                const std::size_t m = i - first, k = j - first, w = std::min(m, options.slopePoints);
                const std::size_t a = std::min(k >= w / 2 ? k - w / 2 : 0, m - w);
                const glm::dquat inv = glm::conjugate(nodes_[j].q);
                for (std::size_t e = a; e < a + w; ++e) r[e] = rotationVectorFromQuat(inv * nodes_[first + e].q);
                nodes_[j].w = lagrangeSlope(r, t, k, options.slopePoints);
            }
        }
        first = i;
    }
}

TrajectoryState TrajectoryInterpolator::stateAtNode(std::size_t i) const {
    const TrajectorySample& s = samples_[i];
    TrajectoryState st;
    st.t = s.t;
    st.position = {s.latDeg, s.lonDeg, s.heightM};
    st.altRef = s.altRef;
    st.ecefM = nodes_[i].p;
    st.ecefVelocityMps = nodes_[i].v;
    st.hasAttitude = nodes_[i].hasAttitude;
    if (st.hasAttitude) {
        st.ecefFromBody = nodes_[i].q;
        st.nedFromBodyHpr = headingPitchRollFromEcefFromBody(st.position, st.ecefFromBody);
    }
    return st;
}

std::optional<TrajectoryState> TrajectoryInterpolator::at(Instant t) const {
    if (t < nodes_.front().t || t > nodes_.back().t) return std::nullopt;
    // First node with time > t; the interval is [k-1, k].
    auto it = std::upper_bound(nodes_.begin(), nodes_.end(), t, [](Instant a, const Node& nd) { return a < nd.t; });
    std::size_t k = static_cast<std::size_t>(it - nodes_.begin());
    if (k == nodes_.size() || nodes_[k - 1].t == t) return stateAtNode(k - 1);
    const Node& a = nodes_[k - 1];
    const Node& b = nodes_[k];
    if (b.breakBefore) {
        if (gaps_ == GapPolicy::Hide) return std::nullopt;
        TrajectoryState held = stateAtNode(k - 1);
        held.t = t;
        held.held = true;
        return held;
    }
    double h = b.t.secondsSince(a.t);
    double u = t.secondsSince(a.t) / h;
    TrajectoryState st;
    st.t = t;
    const HermitePoint hp = hermite(a.p, a.v, b.p, b.v, h, u);
    st.ecefM = hp.position;
    st.ecefVelocityMps = hp.velocity;
    st.position = geodeticFromEcef(st.ecefM);
    st.altRef = u < 0.5 ? a.altRef : b.altRef;
    st.hasAttitude = a.hasAttitude && b.hasAttitude;
    if (st.hasAttitude && attitude_ == AttitudeInterp::TangentHermite) {
        const glm::dvec3 rb = rotationVectorFromQuat(glm::conjugate(a.q) * b.q);
        const glm::dvec3 r = hermite(glm::dvec3(0.0), a.w, rb, inverseRightJacobian(rb, b.w), h, u).position;
        st.ecefFromBody = glm::normalize(a.q * quatFromRotationVector(r));
        st.nedFromBodyHpr = headingPitchRollFromEcefFromBody(st.position, st.ecefFromBody);
    } else if (st.hasAttitude) {
        st.ecefFromBody = slerpShortest(a.q, b.q, u);
        st.nedFromBodyHpr = headingPitchRollFromEcefFromBody(st.position, st.ecefFromBody);
    }
    return st;
}

}  // namespace skylit::sim
