// Recorded trajectories: the one sample model every loader produces, and the loaders.
// A file (Tacview ACMI 2.x text or zip, IGC, GPX 1.0/1.1, or CSV through a documented
// column map: project CSV, JSBSim, Garmin G1000, OpenSky) becomes a Trajectory: a list of
// objects, each a time-ordered list of samples with a UTC instant, a geodetic WGS84
// position whose altitude reference is tagged, an attitude when the file has one (or one
// derived from the track), and the source line. Loading is lenient: a bad record is
// skipped with a located diagnostic, and everything dropped or repaired is counted by
// kind, so nothing read is lost without a trace. A file that cannot be loaded at all
// throws skylit::InputError naming file:line:col and what was expected.
// See docs/trajectories.md for each format's column map and the rules applied.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/input_limits.h"
#include "sim/time.h"

namespace skylit::sim {

enum class TrajectoryFormat {
    AcmiText,    // Tacview ACMI 2.x text (.txt.acmi)
    AcmiZip,     // Tacview ACMI 2.x zipped (.zip.acmi): a ZIP holding one .txt.acmi
    Igc,         // FAI IGC flight recorder file
    Gpx,         // GPX 1.0 or 1.1 tracks
    CsvProject,  // skylit's own CSV (the output of `skylit trajectory sample`)
    CsvJsbsim,   // JSBSim CSV output
    CsvG1000,    // Garmin G1000 data log
    CsvOpenSky,  // OpenSky Network state vectors (historical CSV layout)
};

// What a sample's heightM is measured from. Converting between them needs a geoid model
// (MSL) or the day's pressure (pressure altitudes); the loaders do not guess, they tag.
enum class AltitudeRef {
    Ellipsoid,      // height above the WGS84 ellipsoid, metres
    Msl,            // orthometric height above mean sea level (geoid), metres
    PressureIsa,    // pressure altitude in the ICAO standard atmosphere (1013.25 hPa), metres
    BaroCorrected,  // barometric altitude corrected to the local QNH, metres
};

enum class AttitudeSource { None, Recorded, Derived };

std::string_view toString(TrajectoryFormat f);  // "acmi", "acmi-zip", "igc", "gpx", "csv", ...
std::string_view toString(AltitudeRef r);       // "ellipsoid", "msl", "pressure-isa", "baro"
std::optional<TrajectoryFormat> parseTrajectoryFormat(std::string_view name);

// One recorded state. Angles are in degrees. The attitude is the aircraft body relative
// to the local NED frame at the sample's own position, as intrinsic Z-Y-X angles
// (heading clockwise from true north, pitch nose-up positive, roll right-wing-down
// positive); pitch is not clamped to ±90° (real DCS files reach 104°).
struct TrajectorySample {
    Instant t;
    double latDeg = 0;   // geodetic latitude, [-90, 90]
    double lonDeg = 0;   // longitude, normalised to [-180, 180)
    double heightM = 0;  // see altRef
    AltitudeRef altRef = AltitudeRef::Msl;
    AttitudeSource attitude = AttitudeSource::None;
    double headingDeg = 0;  // valid when attitude != None
    double pitchDeg = 0;
    double rollDeg = 0;
    bool valid = true;                // false: the recorder flagged the fix (IGC 'V'); kept
    bool segmentBreakBefore = false;  // a gap before this sample: not to be bridged
    bool onGround = false;            // the source says so (OpenSky onground)
    long line = 0;                    // 1-based line in the source (0 when not line based)
};

struct TrajectoryObject {
    std::string id;                         // the file's own id (ACMI hex id, OpenSky icao24), or "1", "2", ...
    std::string name;                       // ACMI Name, IGC glider id, GPX track name, OpenSky callsign
    std::string type;                       // ACMI Type tags ("Air+FixedWing"), or "" when the format has none
    std::string colour;                     // ACMI Color ("Red", "Blue", ...: the coalition's), or ""
    std::vector<TrajectorySample> samples;  // strictly increasing in time
    bool hasAttitude() const;               // any sample with a recorded or derived attitude
    bool hasRecordedAttitude() const;
};

// Kinds of repair, each counted. "Dropped" kinds remove a record; the others keep it.
enum class RepairKind : std::uint8_t {
    Duplicate,       // same timestamp as the sample before it: dropped, the first one kept
    StepBack,        // time earlier than the sample before it: dropped
    InvalidFix,      // position impossible (0°N 0°E 'V' fix, out-of-range, jump above the
                     // speed limit, no time, empty required cell): dropped
    Malformed,       // the record could not be parsed: dropped
    Gap,             // a gap above the threshold: the track is split there, nothing dropped
    Flagged,         // kept but flagged (IGC 'V' fix, stale OpenSky vector kept as invalid)
    AttitudeFilled,  // attitude missing on this sample of an attitude-bearing track: derived
    Count_
};
constexpr std::size_t kRepairKinds = static_cast<std::size_t>(RepairKind::Count_);
std::string_view toString(RepairKind k);  // "duplicate", "step_back", "invalid_fix", ...
constexpr bool isDrop(RepairKind k) {
    return k == RepairKind::Duplicate || k == RepairKind::StepBack || k == RepairKind::InvalidFix ||
           k == RepairKind::Malformed;
}

struct TrajectoryWarning {
    long line = 0;  // 0 when it concerns the whole file
    std::string message;
};

struct Trajectory {
    TrajectoryFormat format = TrajectoryFormat::AcmiText;
    std::string file;  // the name used in messages
    std::vector<TrajectoryObject> objects;
    std::vector<TrajectoryWarning> warnings;   // capped per kind; counts stay exact
    std::array<long, kRepairKinds> repairs{};  // per RepairKind
    bool timeIsRelative = false;               // the file has no absolute time; t counts from 2000-01-01
    long dropped() const;                      // sum over the drop kinds
    long count(RepairKind k) const { return repairs[static_cast<std::size_t>(k)]; }
};

struct TrajectoryLoadOptions {
    std::optional<TrajectoryFormat> format;  // skip detection
    // A step longer than max(minGapS, gapFactor * median step) splits the track. ACMI is
    // exempt: it sends a state only when it changes, so long silences are normal there.
    double minGapS = 30.0;
    double gapFactor = 5.0;
    // Fixes that imply a ground speed above this from the last kept fix are dropped as
    // invalid (IGC and GPX only: gliders, paragliders, helicopters, GPS loggers).
    double maxSpeedMps = 150.0;
    // What GPX <ele> is measured from. The GPX schema says MSL; GPSBabel's G1000
    // conversion writes the baro-corrected altitude there, so the user may say so.
    AltitudeRef gpxElevationRef = AltitudeRef::Msl;
    // Bound on the bytes a zipped ACMI may inflate to (zip bombs): the entry is rejected
    // once its inflated text passes this (limits::kMaxAcmiInflatedBytes, docs/limits.md).
    // Lower is allowed (the fuzzers stay under their memory limit); higher is clamped.
    std::size_t maxInflatedBytes = limits::kMaxAcmiInflatedBytes;
    bool deriveAttitude = true;  // derive heading/pitch/roll where the format has none
    std::size_t maxWarningsPerKind = 20;
};

// ISO 8601 UTC as the loaders read it: Instant::parseIso8601, plus the plain
// 'YYYY-MM-DDTHH:MM:SS[.fff]Z' form for years 1800-1949 (missions dated 1944). nullopt
// when it does not parse.
std::optional<Instant> parseTrajectoryInstant(std::string_view text);

// Detects the format from the content (and, only to break ties, the file name). Throws
// InputError naming what was seen when nothing matches.
TrajectoryFormat detectTrajectoryFormat(std::string_view bytes, const std::string& file);

// Loads a file; throws InputError when it cannot be read or holds nothing usable.
Trajectory loadTrajectory(const std::string& path, const TrajectoryLoadOptions& options = {});
// Same, from bytes already in memory (the fuzz targets and tests use this).
Trajectory parseTrajectory(std::string_view bytes, const std::string& file, const TrajectoryLoadOptions& options = {});

}  // namespace skylit::sim
