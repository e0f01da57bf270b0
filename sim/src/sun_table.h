// The layout of the generated Chebyshev table of the geocentric apparent sun (CIRS), kept
// private to sim. sun_table.cpp holds the data; tests/data/sun/make_sun_data.py makes it.
#pragma once

#include <cstdint>

namespace skylit::sim::detail {

inline constexpr int kSunTableSegments = 1728;
inline constexpr int kSunTableDegree = 12;
inline constexpr double kSunTableSegmentDays = 32.0;
inline constexpr double kSunTableStartJdTt = 2433191.5;  // 1949-12-01T00:00:00 TT
inline constexpr double kSunTableUnitAu = 1e-9;

extern const std::int32_t kSunCirsChebyshev[kSunTableSegments * 3 * (kSunTableDegree + 1)];

}  // namespace skylit::sim::detail
