// The sun seen from a point on Earth: the topocentric direction of the sun's centre, as
// unit vectors in the observer's ENU frame and in ECEF, as azimuth and elevation, and as
// apparent elevation after atmospheric refraction. This is the light direction L of the
// renderer (docs/method.md) and drives polar day and night in scenes.
//
// Tiers (measured by `skylit bench sun` against tests/data/sun/sun_vectors.csv; figures in
// bench/RESULTS.md, section "Sun"):
// - SunTier::Precise: at most 1 arcsecond (measured max 0.0075", rms 0.0018"; the tests hold
//   every vector to 0.010" and the rms to 0.0025") from the full IAU 2006/2000A
//   topocentric direction computed by ERFA, 1950-2100, heights -500 m .. 100 km. The sun's
//   geocentric apparent place in CIRS comes from a Chebyshev table (sim/src/sun_table.cpp,
//   fitted to ERFA by tests/data/sun/make_sun_data.py); Earth rotation (ERA, IAU 2000),
//   WGS84 parallax (up to 8.8") and diurnal aberration (up to 0.32") are computed here.
// - SunTier::Almanac: the Astronomical Almanac's low-precision formulas (mean elements,
//   two-term equation of centre, GMST). No table. Measured rms 15.6", max 48.3" (tested:
//   17", 50") over 1950-2100: below a pixel at 60 degrees over 1920 px (113"). It is NOT cheaper than Precise
//   (the table lookup costs ~30 ns; the series costs as much), so it is kept only as a
//   table-free cross-check and for uses that must not carry the 390 KB table.
//
// Conventions and error sources beyond the tier's own: UT1 = UTC (sim/time.h), which can
// move the sun by up to 13.5" in hour angle; no polar motion (up to 0.5" on the sky,
// ERFA's reference omits it too); the geometric direction is to the sun's centre with
// light time and aberration, i.e. the direction in which the centre is seen in vacuum.
// Outside the table span (1949-12-01 .. 2101-02-23 TT) the Precise tier returns NaN.
#pragma once

#include <glm/glm.hpp>

#include "sim/geodesy.h"
#include "sim/time.h"

namespace skylit::sim {

enum class SunTier { Precise, Almanac };
const char* sunTierName(SunTier tier);

// Air at the observer, for refraction. The default is the standard 1010 hPa and 10 C for
// which the refraction formula's constant was fitted.
struct Atmosphere {
    double pressureHpa = 1010.0;
    double temperatureC = 10.0;
};

struct SunDirection {
    glm::dvec3 enu{0.0};                // unit vector, observer's ENU axes, geometric (no refraction)
    glm::dvec3 ecef{0.0};               // the same direction in ECEF (WGS84 / ITRS) axes
    double azimuthDeg = 0.0;            // from north, clockwise (east = 90), [0, 360)
    double elevationDeg = 0.0;          // geometric, [-90, 90]
    double apparentElevationDeg = 0.0;  // with refraction (see refractionDeg)
    double distanceM = 0.0;             // observer to the sun's centre
};

// Atmospheric refraction (apparent minus geometric elevation) in degrees for a geometric
// elevation in degrees: Saemundsson's formula (Sky & Telescope 1986, as used by NREL SPA),
// R = P/1010 * 283/(273 + T) * 1.02 / tan(h + 10.3 / (h + 5.11)) arcminutes. Agrees with
// Bennett's inverse formula to 4" above 15 degrees, 10" from 0 to 15, and 40" from -1 to 0
// (tested); real refraction near the horizon varies by minutes with the weather. Valid from -1
// degree up; below -1 degree it returns 0 (the sun is then below the horizon regardless,
// and the formula diverges near -5.11 degrees). At 90 degrees it gives -0.1" (not clamped).
double refractionDeg(double geometricElevationDeg, const Atmosphere& air = {});

// One isolated evaluation: the slow, obvious path (table lookup, GeographicLib for the
// observer, full rotation). Domain: |lat| <= 90, any longitude, any height (tested
// -500 m .. 100 km), instants 1950-2100 (see the tiers above for accuracy).
SunDirection sunDirection(const Geodetic& observer, Instant t, SunTier tier = SunTier::Precise,
                          const Atmosphere& air = {});

// The geocentric apparent sun in CIRS axes, au (Precise tier's table); NaN outside the span.
glm::dvec3 sunCirsAu(Instant t);
// Earth rotation angle (IAU 2000, ERFA's eraEra00) at UT1 = UTC, radians in [0, 2 pi).
double earthRotationAngleRad(Instant t);

// The fast path for consecutive frames: it keeps the slow celestial part (the table
// evaluation, or the almanac's series) and its rate at one anchor instant and reuses them,
// linearly extrapolated, for instants up to `refreshSeconds` after it. Anchors lie on a
// fixed grid (TAI multiples of refreshSeconds), so a result depends on t alone, never on
// the order of calls (a run split into frame ranges gives the same bits); each call costs
// the Earth rotation, the observer's position and frame, parallax and aberration. The sun's
// celestial direction moves about 0.04"/s; the neglected curvature over 600 s is below
// 0.001", so the cache adds no measurable error at the default 60 s. Not thread-safe:
// one tracker per thread. Results equal sunDirection's to about 1e-9 degrees.
class SunTracker {
public:
    explicit SunTracker(SunTier tier = SunTier::Precise, double refreshSeconds = 60.0);
    SunDirection direction(const Geodetic& observer, Instant t, const Atmosphere& air = {});
    SunTier tier() const { return tier_; }

private:
    void refresh(Instant t);
    SunTier tier_;
    std::int64_t refreshNs_;
    bool valid_ = false;
    Instant cachedAt_;
    glm::dvec3 celestialAu_{0.0};  // CIRS (Precise) or true equator of date (Almanac)
    glm::dvec3 celestialRateAuPerS_{0.0};
    bool ut1OffsetKnown_ = false;  // no leap second within the window: UT1 - TAI is fixed
    std::int64_t ut1MinusTaiNs_ = 0;
};

}  // namespace skylit::sim
