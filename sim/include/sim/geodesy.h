// Geodesy on the WGS84 ellipsoid: geodetic <-> ECEF, the local ENU and NED frames at a
// point, the rotation between the local frames of two points, and aircraft attitude
// (heading, pitch, roll in the local NED frame) as Euler angles, quaternion or matrix.
// GeographicLib does the ellipsoid work behind this header (linked privately into sim).
//
// Names read destination-from-source: `ecefFromNed` takes NED components to ECEF ones.
// Matrices are glm::dmat3 (column-major: m[col][row]); quaternions glm::dquat (w, x, y, z),
// unit length, rotating vectors as v' = q * v.
//
// Poles: at latitude +-90 the east and north directions are not fixed by the point alone.
// They are defined by the longitude given, as the limit along that meridian: north is the
// direction of increasing latitude along it (continuing over the pole), east is north
// turned 90 degrees about the up axis. So heading at a pole is measured from the direction
// in which the given meridian continues, and the frames are continuous as |lat| -> 90.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skylit::sim {

struct Geodetic {
    double latDeg = 0.0;   // [-90, 90], positive north
    double lonDeg = 0.0;   // any value; reduced to [-180, 180) where returned
    double heightM = 0.0;  // above the WGS84 ellipsoid
};

// WGS84 constants (as GeographicLib's Constants).
inline constexpr double kWgs84A = 6378137.0;
inline constexpr double kWgs84F = 1.0 / 298.257223563;

// ECEF (WGS84, metres) of a geodetic point. Exact to rounding (~1 nm). Latitudes outside
// [-90, 90] give NaN (GeographicLib's convention). Any height; tested -500 m .. 100 km.
glm::dvec3 ecefFromGeodetic(const Geodetic& p);
// The same point and, in one evaluation of the sines and cosines of latitude and
// longitude, the local NED axes there: ecefFromNedOut equals ecefFromNed(p.latDeg,
// p.lonDeg) bit for bit (a test holds both equal), for a caller that needs both per object.
glm::dvec3 ecefFromGeodetic(const Geodetic& p, glm::dmat3& ecefFromNedOut);
// Inverse, by GeographicLib's closed form: error below 5 nm for |h| < 10,000 km. Longitude
// in [-180, 180]; at the poles (x = y = 0) longitude is 0.
Geodetic geodeticFromEcef(const glm::dvec3& ecefM);

// Rotations of the local frames at (latDeg, lonDeg); exact to rounding (~1e-16). The
// height does not change the frame (the ellipsoid normal is the same along it).
glm::dmat3 enuFromEcef(double latDeg, double lonDeg);
glm::dmat3 ecefFromEnu(double latDeg, double lonDeg);
glm::dmat3 nedFromEcef(double latDeg, double lonDeg);
glm::dmat3 ecefFromNed(double latDeg, double lonDeg);
// NED <-> ENU is a fixed swap (north, east, down) <-> (east, north, up).
glm::dmat3 enuFromNed();
inline glm::dmat3 nedFromEnu() {
    return enuFromNed();
}  // its own inverse

// Points in the ENU frame whose origin is `origin` (a local tangent plane, exact: no
// flat-earth approximation; the points are ECEF points expressed in the origin's axes).
glm::dvec3 enuFromGeodetic(const Geodetic& origin, const Geodetic& p);
Geodetic geodeticFromEnu(const Geodetic& origin, const glm::dvec3& enuM);

// The rotation from the NED frame at `from` to the NED frame at `to` (vector components,
// no translation). An aircraft 300 km from the scene origin sits about 2.7 degrees off.
glm::dmat3 nedToFromNedFrom(const Geodetic& to, const Geodetic& from);

// Aircraft attitude: aerospace z-y-x Euler angles of the body (x forward, y right,
// z down) in the local NED frame: first heading about down, then pitch about the new
// right axis (nose up positive), then roll about the new forward axis (right wing down
// positive). nedFromBody = Rz(heading) * Ry(pitch) * Rx(roll).
struct HeadingPitchRoll {
    double headingDeg = 0.0;  // clockwise from north; any value in, [0, 360) out
    double pitchDeg = 0.0;    // [-90, 90]
    double rollDeg = 0.0;     // any value in, (-180, 180] out
};

// Exact to rounding. Heading wraps: 360 and 0 give the same rotation, as do any
// heading/roll under pitch = +-90 with the same heading - roll (pitch up) or heading + roll
// (pitch down): that is the gimbal lock.
glm::dquat nedFromBodyQuat(const HeadingPitchRoll& hpr);
// The sine and cosine of half an angle given in degrees, as nedFromBodyQuat forms them: a
// caller whose pitch or roll stays the same forms them once (halfAngle(pitchDeg)).
struct HalfAngle {
    double s = 0.0, c = 1.0;
};
HalfAngle halfAngle(double deg);
// nedFromBodyQuat from the half angles of heading, pitch and roll; equal to it bit for bit.
glm::dquat nedFromBodyQuat(HalfAngle heading, HalfAngle pitch, HalfAngle roll);
glm::dmat3 nedFromBody(const HeadingPitchRoll& hpr);

// Euler angles of a rotation; q and -q give the same angles. Domain: any unit quaternion
// (it is normalized here; a zero quaternion is a broken invariant). Accuracy: the
// round trip hpr -> q -> hpr is within 1e-9 degrees away from the lock (|pitch| < 89.9999);
// near pitch = +-90 the pitch is taken from a well-conditioned atan2 and, within 1e-9 rad
// of +-90, roll is set to 0 and heading takes the whole rotation about the vertical
// (heading - roll at +90, heading + roll at -90), so the result is defined and the
// rotation it gives back is the same to rounding.
HeadingPitchRoll headingPitchRollFromNedFromBody(const glm::dquat& nedFromBodyQ);
HeadingPitchRoll headingPitchRollFromNedFromBody(const glm::dmat3& nedFromBodyM);

// Attitude in ECEF at a point: ecefFromNed(point) * nedFromBody.
glm::dquat ecefFromBodyQuat(const Geodetic& at, const HeadingPitchRoll& hpr);
// The same from ecefFromNed at the point (ecefFromGeodetic's second output) and
// nedFromBody; equal to it bit for bit for those inputs.
glm::dquat ecefFromBodyQuat(const glm::dmat3& ecefFromNedAt, const glm::dquat& nedFromBody);
// Attitude in the scene's ENU frame (origin `sceneOrigin`) of a body at `at` whose
// attitude is given in its own NED frame.
glm::dquat enuFromBodyQuat(const Geodetic& sceneOrigin, const Geodetic& at, const HeadingPitchRoll& hpr);
// Inverse of ecefFromBodyQuat: the attitude, in the NED frame at `at`, of an ECEF rotation.
HeadingPitchRoll headingPitchRollFromEcefFromBody(const Geodetic& at, const glm::dquat& ecefFromBodyQ);

}  // namespace skylit::sim
