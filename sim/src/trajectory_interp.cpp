// Cubic Hermite position and slerped attitude between the samples of one object; see
// sim/trajectory_interp.h for the method, the gap policy and the accuracy.
#include "sim/trajectory_interp.h"

#include <algorithm>
#include <cmath>

#include "sim/error.h"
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

HermitePoint hermite(const glm::dvec3& p0, const glm::dvec3& v0, const glm::dvec3& p1, const glm::dvec3& v1,
                     double hS, double u) {
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d01 = -6 * u2 + 6 * u, d11 = 3 * u2 - 2 * u;
    return {p0 * h00 + v0 * (hS * h10) + p1 * h01 + v1 * (hS * h11),
            (p0 * d00 + p1 * d01) / hS + v0 * d10 + v1 * d11};
}

TrajectoryInterpolator::TrajectoryInterpolator(const TrajectoryObject& object, GapPolicy gaps)
    : samples_(object.samples), gaps_(gaps) {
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
        nd.q = nd.hasAttitude ? ecefFromBodyQuat({s.latDeg, s.lonDeg, s.heightM},
                                                 {s.headingDeg, s.pitchDeg, s.rollDeg})
                              : glm::dquat(1, 0, 0, 0);
        nd.breakBefore = i > 0 && s.segmentBreakBefore;
        nd.altRef = s.altRef;
        // Sign continuity: each quaternion on the same hemisphere as the one before it.
        if (i > 0 && !nd.breakBefore && glm::dot(nodes_[i - 1].q, nd.q) < 0.0) nd.q = -nd.q;
    }
    // Velocities: three-point parabola slopes within each segment (O(h²), also at the
    // segment ends); a gap is never differenced across.
    std::size_t first = 0;
    std::vector<glm::dvec3> p;
    std::vector<double> t;
    for (std::size_t i = 1; i <= n; ++i) {
        if (i < n && !nodes_[i].breakBefore) continue;
        p.clear();
        t.clear();
        for (std::size_t j = first; j < i; ++j) {
            p.push_back(nodes_[j].p);
            t.push_back(nodes_[j].t.secondsSince(nodes_[first].t));
        }
        for (std::size_t j = first; j < i; ++j) nodes_[j].v = traj::parabolaSlope(p, t, j - first);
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
    auto it = std::upper_bound(nodes_.begin(), nodes_.end(), t,
                               [](Instant a, const Node& nd) { return a < nd.t; });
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
    if (st.hasAttitude) {
        st.ecefFromBody = slerpShortest(a.q, b.q, u);
        st.nedFromBodyHpr = headingPitchRollFromEcefFromBody(st.position, st.ecefFromBody);
    }
    return st;
}

}  // namespace skylit::sim
