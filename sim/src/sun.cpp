// The sun's topocentric direction. Two stages: a celestial one that depends only on time
// (the geocentric apparent sun, from the Chebyshev table or the almanac series) and a
// terrestrial one per observer (Earth rotation, the observer's WGS84 position and axes,
// parallax, diurnal aberration, azimuth and elevation). sunDirection runs both every time
// and is the reference; SunTracker caches the celestial stage across frames.
#include "sim/sun.h"

#include <cmath>
#include <limits>
#include <optional>

#include "base/check.h"
#include "sun_table.h"

namespace skylit::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kAuM = 149597870700.0;
constexpr double kLightMPerS = 299792458.0;
constexpr double kEarthRateRadPerS = kTwoPi * 1.00273781191135448 / 86400.0;
constexpr double kArcsecToRad = kDegToRad / 3600.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Days of TT since J2000.0, from the split date so that no precision is lost before the
// subtraction.
double daysTtSinceJ2000(Instant t) {
    const SplitDate jd = t.jdTt();
    return (jd.day - 2451545.0) + jd.fraction;
}

glm::dvec3 chebyshevCirsAu(Instant t) {
    using namespace detail;
    const SplitDate jd = t.jdTt();
    const double local = (jd.day - kSunTableStartJdTt) + jd.fraction;
    const double seg = std::floor(local / kSunTableSegmentDays);
    if (!(seg >= 0.0 && seg < kSunTableSegments)) return glm::dvec3(kNaN);
    const double x = 2.0 * (local - seg * kSunTableSegmentDays) / kSunTableSegmentDays - 1.0;
    const std::int32_t* c = kSunCirsChebyshev + static_cast<std::size_t>(seg) * 3 * (kSunTableDegree + 1);
    glm::dvec3 out;
    for (int axis = 0; axis < 3; ++axis, c += kSunTableDegree + 1) {
        // Clenshaw's recurrence: stable, and one multiply-add per coefficient.
        double b1 = 0.0, b2 = 0.0;
        for (int k = kSunTableDegree; k >= 1; --k) {
            const double b0 = 2.0 * x * b1 - b2 + static_cast<double>(c[k]);
            b2 = b1;
            b1 = b0;
        }
        out[axis] = (x * b1 - b2 + static_cast<double>(c[0])) * kSunTableUnitAu;
    }
    return out;
}

// The Astronomical Almanac's low-precision sun: apparent place, true equator and equinox
// of date, au. Stated there as 0.01 degree for 1950-2050.
glm::dvec3 almanacEquinoxAu(Instant t) {
    const double n = daysTtSinceJ2000(t);
    const double meanLonDeg = 280.460 + 0.9856474 * n;
    const double g = (357.528 + 0.9856003 * n) * kDegToRad;
    const double lambda = (meanLonDeg + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g)) * kDegToRad;
    const double r = 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2.0 * g);
    const double eps = (23.439 - 0.0000004 * n) * kDegToRad;
    return r * glm::dvec3(std::cos(lambda), std::cos(eps) * std::sin(lambda), std::sin(eps) * std::sin(lambda));
}

glm::dvec3 celestialAu(SunTier tier, Instant t) {
    return tier == SunTier::Precise ? chebyshevCirsAu(t) : almanacEquinoxAu(t);
}

// The angle about the pole from the celestial frame of `tier` to ITRS: the ERA for CIRS,
// Greenwich mean sidereal time (IAU 2006, eraGmst06 with UT1 = UTC) for the equinox frame.
double rotationAngleRad(SunTier tier, Instant t, double era) {
    if (tier == SunTier::Precise) return era;
    const double c = t.julianCenturiesTt();
    const double arcsec =
        0.014506 + (4612.156534 + (1.3915817 + (-0.00000044 + (-0.000029956 + -0.0000000368 * c) * c) * c) * c) * c;
    return std::fmod(era + arcsec * kArcsecToRad, kTwoPi);
}

// ITRS = R3(angle) * celestial: a rotation of the axes by `angle` about z.
glm::dvec3 itrsFromCelestial(const glm::dvec3& v, double angleRad) {
    const double s = std::sin(angleRad), c = std::cos(angleRad);
    return {c * v.x + s * v.y, -s * v.x + c * v.y, v.z};
}

// The terrestrial stage shared by both paths once the observer's position and axes are
// known: parallax, diurnal aberration, then the observer's angles.
SunDirection finish(const glm::dvec3& sunItrsM, const glm::dvec3& observerM, const glm::dvec3& east,
                    const glm::dvec3& north, const glm::dvec3& up, const Atmosphere& air) {
    const glm::dvec3 topo = sunItrsM - observerM;
    const double dist = glm::length(topo);
    // The observer moves at omega x r in the celestial frame (up to 465 m/s, 0.32").
    const glm::dvec3 velocityOverC = glm::dvec3(-observerM.y, observerM.x, 0.0) * (kEarthRateRadPerS / kLightMPerS);
    const glm::dvec3 u = glm::normalize(topo / dist + velocityOverC);
    SunDirection out;
    out.ecef = u;
    out.enu = glm::dvec3(glm::dot(u, east), glm::dot(u, north), glm::dot(u, up));
    double az = std::atan2(out.enu.x, out.enu.y) * kRadToDeg;
    if (az < 0.0) az += 360.0;
    if (az >= 360.0) az -= 360.0;
    out.azimuthDeg = az;
    out.elevationDeg = std::atan2(out.enu.z, std::hypot(out.enu.x, out.enu.y)) * kRadToDeg;
    out.apparentElevationDeg = out.elevationDeg + refractionDeg(out.elevationDeg, air);
    out.distanceM = dist;
    return out;
}

SunDirection nanDirection() {
    SunDirection d;
    d.enu = d.ecef = glm::dvec3(kNaN);
    d.azimuthDeg = d.elevationDeg = d.apparentElevationDeg = d.distanceM = kNaN;
    return d;
}

// UT1 - TAI in nanoseconds under the UT1 = UTC convention, from the split dates.
std::int64_t ut1MinusTaiNs(Instant t) {
    const SplitDate ut1 = t.jdUt1(), tai = t.jdTai();
    return std::llround(((ut1.day - tai.day) + (ut1.fraction - tai.fraction)) * 86400e9);
}

// The ERA (eraEra00) from UT1 nanoseconds since 2000-01-01T00:00:00 UT1 (JD 2451544.5): the
// same formula as earthRotationAngleRad, with the whole days split off in integers.
double eraFromUt1Ns(std::int64_t ut1Ns) {
    constexpr std::int64_t kNsPerDay = 86'400'000'000'000;
    std::int64_t days = ut1Ns / kNsPerDay;
    std::int64_t rem = ut1Ns - days * kNsPerDay;
    if (rem < 0) rem += kNsPerDay, --days;
    const double fraction = static_cast<double>(rem) / static_cast<double>(kNsPerDay);
    const double du = (static_cast<double>(days) - 0.5) + fraction;
    const double turns = 0.5 + fraction + 0.7790572732640 + 0.00273781191135448 * du;
    return kTwoPi * (turns - std::floor(turns));
}

}  // namespace

const char* sunTierName(SunTier tier) {
    return tier == SunTier::Precise ? "precise" : "almanac";
}

double refractionDeg(double geometricElevationDeg, const Atmosphere& air) {
    const double h = geometricElevationDeg;
    if (!(h >= -1.0)) return 0.0;
    const double arcmin = (air.pressureHpa / 1010.0) * (283.0 / (273.0 + air.temperatureC)) * 1.02 /
                          std::tan((h + 10.3 / (h + 5.11)) * kDegToRad);
    return arcmin / 60.0;
}

double earthRotationAngleRad(Instant t) {
    const SplitDate jd = t.jdUt1();
    const double du = (jd.day - 2451545.0) + jd.fraction;
    // The whole days contribute whole turns; keep only fractions before scaling (eraEra00).
    const double turns = std::fmod(jd.day, 1.0) + jd.fraction + 0.7790572732640 + 0.00273781191135448 * du;
    double era = kTwoPi * std::fmod(turns, 1.0);
    if (era < 0.0) era += kTwoPi;
    return era;
}

glm::dvec3 sunCirsAu(Instant t) {
    return chebyshevCirsAu(t);
}

SunDirection sunDirection(const Geodetic& observer, Instant t, SunTier tier, const Atmosphere& air) {
    const glm::dvec3 celestial = celestialAu(tier, t);
    if (!std::isfinite(celestial.x) || !(std::fabs(observer.latDeg) <= 90.0)) return nanDirection();
    const glm::dvec3 sunItrsM = itrsFromCelestial(celestial, rotationAngleRad(tier, t, earthRotationAngleRad(t))) *
                                kAuM;
    const glm::dmat3 ecefFromEnuM = ecefFromEnu(observer.latDeg, observer.lonDeg);
    return finish(sunItrsM, ecefFromGeodetic(observer), ecefFromEnuM[0], ecefFromEnuM[1], ecefFromEnuM[2], air);
}

SunTracker::SunTracker(SunTier tier, double refreshSeconds)
    : tier_(tier), refreshNs_(static_cast<std::int64_t>(refreshSeconds * 1e9)) {
    SKYLIT_CHECK(refreshSeconds >= 0.0 && refreshSeconds <= 3600.0);
}

void SunTracker::refresh(Instant t) {
    // A central difference over +-300 s: the rate's own error (curvature) is ~1e-13 au/s.
    // Within 300 s of either end of the Instant range (the last minutes of 2100) it is
    // one-sided, ~1e-11 au/s: over the refresh window that is under 1e-9 au (0.2 mas).
    constexpr double kHalfStepS = 300.0;
    cachedAt_ = t;
    celestialAu_ = celestialAu(tier_, t);
    const std::optional<Instant> ahead = t.tryPlusSeconds(kHalfStepS), behind = t.tryPlusSeconds(-kHalfStepS);
    if (ahead && behind) {
        celestialRateAuPerS_ = (celestialAu(tier_, *ahead) - celestialAu(tier_, *behind)) / (2.0 * kHalfStepS);
    } else if (behind) {
        celestialRateAuPerS_ = (celestialAu_ - celestialAu(tier_, *behind)) / kHalfStepS;
    } else {
        SKYLIT_CHECK(ahead);  // the range is 301 years wide
        celestialRateAuPerS_ = (celestialAu(tier_, *ahead) - celestialAu_) / kHalfStepS;
    }
    valid_ = std::isfinite(celestialAu_.x) && std::isfinite(celestialRateAuPerS_.x);
    // UT1 - TAI steps only at a leap second; keep it when none falls inside the window.
    const std::int64_t off = ut1MinusTaiNs(t);
    const Instant lo = Instant::fromTaiNanoseconds(t.taiNanoseconds() - refreshNs_);
    const Instant hi = Instant::fromTaiNanoseconds(t.taiNanoseconds() + refreshNs_);
    ut1OffsetKnown_ = ut1MinusTaiNs(lo) == off && ut1MinusTaiNs(hi) == off;
    ut1MinusTaiNs_ = off;
}

SunDirection SunTracker::direction(const Geodetic& observer, Instant t, const Atmosphere& air) {
    // The anchor is t floored to a multiple of the refresh interval (TAI), so a result
    // depends on t alone and not on which instants were asked before: a run split into
    // ranges gives the same bits as the whole run.
    Instant anchor = t;
    if (refreshNs_ > 0) {
        const std::int64_t ns = t.taiNanoseconds();
        std::int64_t q = ns / refreshNs_;
        if (ns % refreshNs_ < 0) --q;
        anchor = Instant::fromTaiNanoseconds(q * refreshNs_);
    }
    if (!valid_ || anchor.taiNanoseconds() != cachedAt_.taiNanoseconds()) {
        refresh(anchor);
        if (!valid_) return nanDirection();
    }
    if (!(std::fabs(observer.latDeg) <= 90.0)) return nanDirection();
    const glm::dvec3 celestial = celestialAu_ +
                                 celestialRateAuPerS_ * (static_cast<double>(t.nanosecondsSince(cachedAt_)) * 1e-9);
    const double era = ut1OffsetKnown_ ? eraFromUt1Ns(t.taiNanoseconds() + ut1MinusTaiNs_) : earthRotationAngleRad(t);
    const double angle = rotationAngleRad(tier_, t, era);
    const glm::dvec3 sunItrsM = itrsFromCelestial(celestial, angle) * kAuM;

    // The observer's WGS84 position and axes in closed form, sharing one set of sines.
    const double lat = observer.latDeg * kDegToRad, lon = observer.lonDeg * kDegToRad;
    const double sphi = std::sin(lat), cphi = std::cos(lat), slam = std::sin(lon), clam = std::cos(lon);
    constexpr double e2 = kWgs84F * (2.0 - kWgs84F);
    const double n = kWgs84A / std::sqrt(1.0 - e2 * sphi * sphi);
    const glm::dvec3 observerM((n + observer.heightM) * cphi * clam, (n + observer.heightM) * cphi * slam,
                               (n * (1.0 - e2) + observer.heightM) * sphi);
    return finish(sunItrsM, observerM, {-slam, clam, 0.0}, {-sphi * clam, -sphi * slam, cphi},
                  {cphi * clam, cphi * slam, sphi}, air);
}

}  // namespace skylit::sim
