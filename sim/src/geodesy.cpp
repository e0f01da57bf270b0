// WGS84 geodesy and attitude. GeographicLib's Geocentric does geodetic <-> ECEF; the
// local frames are built here from exact degree-argument sines (GeographicLib's sincosd,
// so that 90 and 180 degrees give exact 0 and 1) and attitude uses closed forms of the
// z-y-x rotation, with the gimbal lock at pitch +-90 handled explicitly.
#include "sim/geodesy.h"

#include <vector>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Math.hpp>
#include <cmath>

#include "base/check.h"

namespace skylit::sim {
namespace {

using GeographicLib::Math;

struct LocalAxes {
    glm::dvec3 east, north, up;  // ECEF components of the local unit vectors
};

LocalAxes localAxes(double latDeg, double lonDeg) {
    double sphi = 0, cphi = 0, slam = 0, clam = 0;
    Math::sincosd(latDeg, sphi, cphi);
    Math::sincosd(lonDeg, slam, clam);
    return {{-slam, clam, 0.0}, {-sphi * clam, -sphi * slam, cphi}, {cphi * clam, cphi * slam, sphi}};
}

double wrapHeading(double deg) {
    double h = std::fmod(deg, 360.0);
    if (h < 0) h += 360.0;
    if (h >= 360.0) h -= 360.0;  // -1e-20 + 360 rounds to 360
    return h;
}
double wrapRoll(double deg) {
    double r = std::fmod(deg, 360.0);
    if (r > 180.0) r -= 360.0;
    if (r <= -180.0) r += 360.0;
    return r;
}

constexpr double kRadToDeg = 57.295779513082320876798154814105;

// Euler angles of a unit quaternion q = qz(heading) qy(pitch) qx(roll). Expanding the
// product in half angles gives, with s = (heading + roll)/2 and d = (heading - roll)/2:
//   w + y = cos d (cos p/2 + sin p/2),  z - x = sin d (cos p/2 + sin p/2),
//   w - y = cos s (cos p/2 - sin p/2),  z + x = sin s (cos p/2 - sin p/2).
// Each of s and d is then a well-conditioned atan2 except at the one lock where its factor
// vanishes, and pitch follows from the two factors without an asin. So the angles stay
// accurate right up to the lock, and q and -q give the same angles (both s and d move by pi).
HeadingPitchRoll anglesFromQuat(const glm::dquat& q) {
    const double plus = std::hypot(q.w + q.y, q.z - q.x);   // cos p/2 + sin p/2, >= 0
    const double minus = std::hypot(q.w - q.y, q.z + q.x);  // cos p/2 - sin p/2, >= 0
    HeadingPitchRoll out;
    out.pitchDeg = 2.0 * std::atan2(plus - minus, plus + minus) * kRadToDeg;
    double d = std::atan2(q.z - q.x, q.w + q.y);
    double s = std::atan2(q.z + q.x, q.w - q.y);
    // Within 1e-9 rad of a lock one of the two is noise: set roll to 0 (s = d) there.
    if (minus < 1e-9) {
        s = d;
        out.pitchDeg = 90.0;
    } else if (plus < 1e-9) {
        d = s;
        out.pitchDeg = -90.0;
    }
    out.headingDeg = wrapHeading((s + d) * kRadToDeg);
    out.rollDeg = wrapRoll((s - d) * kRadToDeg);
    return out;
}

}  // namespace

glm::dvec3 ecefFromGeodetic(const Geodetic& p) {
    glm::dvec3 out;
    GeographicLib::Geocentric::WGS84().Forward(p.latDeg, p.lonDeg, p.heightM, out.x, out.y, out.z);
    return out;
}

glm::dvec3 ecefFromGeodetic(const Geodetic& p, glm::dmat3& ecefFromNedOut) {
    // GeographicLib's rotation is the ENU axes as columns, row-major, formed from the same
    // sincosd of latitude and longitude (and the same products) as localAxes.
    thread_local std::vector<double> m(9);
    glm::dvec3 out;
    GeographicLib::Geocentric::WGS84().Forward(p.latDeg, p.lonDeg, p.heightM, out.x, out.y, out.z, m);
    const glm::dvec3 east(m[0], m[3], m[6]), north(m[1], m[4], m[7]), up(m[2], m[5], m[8]);
    ecefFromNedOut = glm::dmat3(north, east, -up);
    return out;
}

Geodetic geodeticFromEcef(const glm::dvec3& ecefM) {
    Geodetic g;
    GeographicLib::Geocentric::WGS84().Reverse(ecefM.x, ecefM.y, ecefM.z, g.latDeg, g.lonDeg, g.heightM);
    return g;
}

glm::dmat3 ecefFromEnu(double latDeg, double lonDeg) {
    const LocalAxes a = localAxes(latDeg, lonDeg);
    return glm::dmat3(a.east, a.north, a.up);
}
glm::dmat3 enuFromEcef(double latDeg, double lonDeg) {
    return glm::transpose(ecefFromEnu(latDeg, lonDeg));
}
glm::dmat3 ecefFromNed(double latDeg, double lonDeg) {
    const LocalAxes a = localAxes(latDeg, lonDeg);
    return glm::dmat3(a.north, a.east, -a.up);
}
glm::dmat3 nedFromEcef(double latDeg, double lonDeg) {
    return glm::transpose(ecefFromNed(latDeg, lonDeg));
}
glm::dmat3 enuFromNed() {
    return glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1));
}

glm::dvec3 enuFromGeodetic(const Geodetic& origin, const Geodetic& p) {
    return enuFromEcef(origin.latDeg, origin.lonDeg) * (ecefFromGeodetic(p) - ecefFromGeodetic(origin));
}
Geodetic geodeticFromEnu(const Geodetic& origin, const glm::dvec3& enuM) {
    return geodeticFromEcef(ecefFromGeodetic(origin) + ecefFromEnu(origin.latDeg, origin.lonDeg) * enuM);
}

glm::dmat3 nedToFromNedFrom(const Geodetic& to, const Geodetic& from) {
    return nedFromEcef(to.latDeg, to.lonDeg) * ecefFromNed(from.latDeg, from.lonDeg);
}

HalfAngle halfAngle(double deg) {
    HalfAngle h;
    Math::sincosd(0.5 * deg, h.s, h.c);
    return h;
}

glm::dquat nedFromBodyQuat(const HeadingPitchRoll& hpr) {
    return nedFromBodyQuat(halfAngle(hpr.headingDeg), halfAngle(hpr.pitchDeg), halfAngle(hpr.rollDeg));
}

glm::dquat nedFromBodyQuat(HalfAngle heading, HalfAngle pitch, HalfAngle roll) {
    const double sh = heading.s, ch = heading.c, sp = pitch.s, cp = pitch.c, sr = roll.s, cr = roll.c;
    // q = qz(heading) * qy(pitch) * qx(roll), expanded.
    return glm::dquat(ch * cp * cr + sh * sp * sr, ch * cp * sr - sh * sp * cr, ch * sp * cr + sh * cp * sr,
                      sh * cp * cr - ch * sp * sr);
}

glm::dmat3 nedFromBody(const HeadingPitchRoll& hpr) {
    double sh = 0, ch = 0, sp = 0, cp = 0, sr = 0, cr = 0;
    Math::sincosd(hpr.headingDeg, sh, ch);
    Math::sincosd(hpr.pitchDeg, sp, cp);
    Math::sincosd(hpr.rollDeg, sr, cr);
    // Columns are the body axes in NED: Rz(h) * Ry(p) * Rx(r).
    return glm::dmat3(glm::dvec3(ch * cp, sh * cp, -sp),
                      glm::dvec3(ch * sp * sr - sh * cr, sh * sp * sr + ch * cr, cp * sr),
                      glm::dvec3(ch * sp * cr + sh * sr, sh * sp * cr - ch * sr, cp * cr));
}

HeadingPitchRoll headingPitchRollFromNedFromBody(const glm::dquat& nedFromBodyQ) {
    const double n = glm::length(nedFromBodyQ);
    SKYLIT_CHECK(n > 0.0 && std::isfinite(n));
    return anglesFromQuat(nedFromBodyQ / n);
}
HeadingPitchRoll headingPitchRollFromNedFromBody(const glm::dmat3& nedFromBodyM) {
    return anglesFromQuat(glm::normalize(glm::quat_cast(nedFromBodyM)));
}

glm::dquat ecefFromBodyQuat(const Geodetic& at, const HeadingPitchRoll& hpr) {
    return ecefFromBodyQuat(ecefFromNed(at.latDeg, at.lonDeg), nedFromBodyQuat(hpr));
}
glm::dquat ecefFromBodyQuat(const glm::dmat3& ecefFromNedAt, const glm::dquat& nedFromBody) {
    return glm::normalize(glm::quat_cast(ecefFromNedAt) * nedFromBody);
}
glm::dquat enuFromBodyQuat(const Geodetic& sceneOrigin, const Geodetic& at, const HeadingPitchRoll& hpr) {
    const glm::dmat3 enuFromNedAt = enuFromEcef(sceneOrigin.latDeg, sceneOrigin.lonDeg) *
                                    ecefFromNed(at.latDeg, at.lonDeg);
    return glm::normalize(glm::quat_cast(enuFromNedAt) * nedFromBodyQuat(hpr));
}
HeadingPitchRoll headingPitchRollFromEcefFromBody(const Geodetic& at, const glm::dquat& ecefFromBodyQ) {
    const double n = glm::length(ecefFromBodyQ);
    SKYLIT_CHECK(n > 0.0 && std::isfinite(n));
    return anglesFromQuat(glm::normalize(glm::quat_cast(nedFromEcef(at.latDeg, at.lonDeg)) * (ecefFromBodyQ / n)));
}

}  // namespace skylit::sim
