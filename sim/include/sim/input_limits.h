// Every bound skylit puts on what it reads from outside, in one place: file sizes, counts
// claimed by headers, nesting depth, plausible physical ranges. A loader checks a claimed
// count against these (and against the bytes left in the file) before it reserves
// anything, so that no input can make skylit allocate more than a small multiple of the
// limit or run for longer than a few seconds. docs/limits.md holds the same table with
// the reason for each value; a test checks that the two agree. A limit that is hit is a
// located InputError naming the limit (limitMessage below), never an abort or bad_alloc.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace skylit::limits {

// Files read whole (recordings, meshes, scene files). The largest real input seen, an
// hour-long multiplayer ACMI, is a few hundred MB of text; past 1 GiB a user should cut
// the recording. Raising: not at run time (the parsed form is several times the text).
inline constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t{1} << 30;  // 1 GiB
// Scene files are a few kB; 16 MiB leaves room for generated scenes with thousands of
// object groups.
inline constexpr std::uint64_t kMaxSceneFileBytes = std::uint64_t{16} << 20;  // 16 MiB

// A zipped ACMI entry's inflated text. Deflate reaches about 1032:1, so a ratio cap cannot
// stop a bomb; only an absolute cap can. 256 MiB of ACMI text is about 5 M samples (an
// hour of 140 aircraft at 10 Hz); a larger recording can be unzipped and loaded as text,
// which is bounded only by kMaxInputFileBytes.
inline constexpr std::uint64_t kMaxAcmiInflatedBytes = std::uint64_t{256} << 20;  // 256 MiB
// Objects and samples per recording. 100 000 objects covers a day of a region's traffic
// (OpenSky); 20 M samples is about 1.6 GB parsed, the most a 2 GiB host should give.
inline constexpr std::size_t kMaxTrajectoryObjects = 100'000;
inline constexpr std::size_t kMaxTrajectorySamples = 20'000'000;

// Meshes. A count in a header (OFF, PLY) is checked against the bytes left: every record
// takes at least kMinBytesPerCount bytes ("0 " in ASCII, one byte in binary PLY), so no
// honest file claims more records than bytes. The absolute caps bound what a large but
// honest file may allocate: 16 M vertices and faces is far above any aircraft model
// (skylit's largest is 4 032 triangles) and about 1.5 GB of OpenMesh structures.
inline constexpr std::size_t kMaxMeshVertices = 16'000'000;
inline constexpr std::size_t kMaxMeshFaces = 16'000'000;
// Corners of one polygon. OBJ, OFF and PLY allow any; a ring of 1 M corners is
// triangulated in O(n log n) and fits easily, anything above it is not a model.
inline constexpr std::size_t kMaxPolygonCorners = 1'000'000;

// Scene files. TOML nesting (tables, arrays, dotted keys) past 64 levels is no scene
// skylit reads (it uses 3); the check runs before the parser, whose recursion would
// otherwise exhaust the stack.
inline constexpr int kMaxTomlDepth = 64;
// Objects one scene may place (the sum of every group's count) and groups one scene may
// hold: a whole airspace is 10^5 aircraft; 10^7 leaves room for scaling tests and still
// fits in memory (about 1 KB each).
inline constexpr std::uint64_t kMaxSceneObjects = 10'000'000;
inline constexpr std::size_t kMaxSceneObjectGroups = 100'000;
// Copies one [[objects]] group may make (its count): a group is one formation or one
// stream of traffic; a whole airspace takes several groups.
inline constexpr std::size_t kMaxObjectsPerGroup = 100'000;
// Rules of a scene's model table ([[models.map]]) and the characters of one rule's type
// or name pattern: every recorded object is tried against each rule, so the product
// bounds the matching work; a thousand rules covers every type a simulator names.
inline constexpr std::size_t kMaxModelRules = 1'000;
inline constexpr std::size_t kMaxModelPatternChars = 1'024;
// Numbers and ranges in one rule's cigi_type: a rule names the entity types of one model,
// and a CIGI entity's type is looked up across every rule's ranges when it changes.
inline constexpr std::size_t kMaxModelCigiTypeRanges = 256;
// Headless frame rate (output.frame_rate_hz). Below 1 Hz a run is no animation (a
// time-lapse raises time.rate instead); above 1 kHz no display or video can show the
// frames. A run must also end by kLastYear: frames / rate * time.rate is checked.
inline constexpr double kMinFrameRateHz = 1.0;
inline constexpr double kMaxFrameRateHz = 1000.0;

// Plausible physical ranges; outside them a sample is dropped and counted as
// invalid_fix. Heights: the Dead Sea shore is -430 m, a recorded pressure altitude
// can read lower in a strong high; 1 000 km keeps every low orbit (the JSBSim ball
// example orbits at 244 km). Speeds: 12 km/s is above Earth's escape speed.
inline constexpr double kMinPlausibleHeightM = -2'000.0;
inline constexpr double kMaxPlausibleHeightM = 1'000'000.0;
inline constexpr double kMaxPlausibleSpeedMps = 12'000.0;

// Times. Calendar conversion, the leap-second table and the sun's series hold for
// 1950..2100, and so does every time a scene or the command line gives. Recordings may go
// back to 1800: a recording's time is its mission's date, and real DCS files are dated
// 1944 (Instant::kEarliestTaiNs). An offset added to an instant may not exceed 9e9 s
// (285 years), which keeps the int64 nanosecond count from overflowing.
inline constexpr int kFirstYear = 1950;
inline constexpr int kLastYear = 2100;
inline constexpr int kFirstRecordingYear = 1800;
inline constexpr double kMaxTimeOffsetS = 9.0e9;

// Live FlightGear native-FDM streams (sim/live_pose.h, sim/net_fdm_listener.h): when a
// stream starts afresh, and when another sender may take it over. docs/live-input.md gives
// the reasons at length.
// A packet this far from the newest one beyond what the fastest plausible body
// (kMaxPlausibleSpeedMps) covers in the receive interval is a jump (a reset, a reposition,
// a forged packet). The slack covers packets that queued and arrive in a burst: at 12 km/s
// a 60 Hz step is 200 m, and a 10 Hz sender's step at 250 m/s is 25 m.
inline constexpr double kLiveJumpSlackM = 1'000.0;
// A step back in FGNetFDM's cur_time (whole Unix seconds of sim time) of at least this is a
// rewind of the sim (a reset, a replay): honest reordering moves it back at most 1 s.
inline constexpr double kLiveSimTimeStepBackS = 2.0;
// A stream whose every packet has been late (behind the newest accepted one) for this long
// and this many packets starts afresh: network reordering holds a packet up by milliseconds
// (and one later than the 50 ms render delay is useless anyway), so a quarter second of
// nothing but late packets means the newest packet, not the stream, is wrong. The count
// keeps a slow sender (a few Hz) from restarting on one overtaken packet.
inline constexpr double kLiveLateRunRestartS = 0.25;
inline constexpr int kLiveLateRunRestartPackets = 5;
// Another sender takes a stream over (without from=ADDR:PORT) only when the locked sender
// has been silent this long: FlightGear sends at 10..120 Hz, so a live sender is never
// silent for half a second, while a restarted fgfs (a new source port) is followed.
inline constexpr double kLiveSenderSilenceS = 0.5;

// CIGI image-generator sessions (sim/cigi_session.h, docs/cigi.md). Entity ids are 16-bit,
// so a host could name 65 536 entities; each costs a pose ring (about 10 kB), so the table
// holds at most this many, and an Entity Control that would create one more is refused
// and counted as table_full. A CIGI IG scene is a few hundred entities.
inline constexpr std::size_t kMaxCigiEntities = 4096;
// Views (View Definition / View Control ids, also 16-bit): an IG channel has a few.
inline constexpr std::size_t kMaxCigiViews = 256;
// Attach chains (an entity attached to an entity attached to ...): a deeper chain, or a
// cycle, is not drawn (a refuelling boom on a tanker is two levels).
inline constexpr int kMaxCigiAttachDepth = 16;
// The extrapolation horizon while the host gives an entity's rates (Rate Control): CIGI
// lets a host send rates and stop sending positions, so the IG moves the entity on for this
// long past its last position, then holds it.
inline constexpr double kCigiRateExtrapolationS = 2.0;
// A step back in the host's timestamp (or frame number) of at least this is a host restart:
// the session starts afresh. Honest reordering moves it back by a frame or two.
inline constexpr double kCigiHostRestartStepBackS = 1.0;

// Every limit above by name, for the test that holds docs/limits.md to these values.
struct LimitEntry {
    std::string_view name;
    double value;
};
inline constexpr LimitEntry kAllLimits[] = {
    {"kMaxInputFileBytes", static_cast<double>(kMaxInputFileBytes)},
    {"kMaxSceneFileBytes", static_cast<double>(kMaxSceneFileBytes)},
    {"kMaxAcmiInflatedBytes", static_cast<double>(kMaxAcmiInflatedBytes)},
    {"kMaxTrajectoryObjects", static_cast<double>(kMaxTrajectoryObjects)},
    {"kMaxTrajectorySamples", static_cast<double>(kMaxTrajectorySamples)},
    {"kMaxMeshVertices", static_cast<double>(kMaxMeshVertices)},
    {"kMaxMeshFaces", static_cast<double>(kMaxMeshFaces)},
    {"kMaxPolygonCorners", static_cast<double>(kMaxPolygonCorners)},
    {"kMaxTomlDepth", static_cast<double>(kMaxTomlDepth)},
    {"kMaxSceneObjects", static_cast<double>(kMaxSceneObjects)},
    {"kMaxSceneObjectGroups", static_cast<double>(kMaxSceneObjectGroups)},
    {"kMaxObjectsPerGroup", static_cast<double>(kMaxObjectsPerGroup)},
    {"kMaxModelRules", static_cast<double>(kMaxModelRules)},
    {"kMaxModelPatternChars", static_cast<double>(kMaxModelPatternChars)},
    {"kMaxModelCigiTypeRanges", static_cast<double>(kMaxModelCigiTypeRanges)},
    {"kMinFrameRateHz", kMinFrameRateHz},
    {"kMaxFrameRateHz", kMaxFrameRateHz},
    {"kMinPlausibleHeightM", kMinPlausibleHeightM},
    {"kMaxPlausibleHeightM", kMaxPlausibleHeightM},
    {"kMaxPlausibleSpeedMps", kMaxPlausibleSpeedMps},
    {"kFirstYear", static_cast<double>(kFirstYear)},
    {"kLastYear", static_cast<double>(kLastYear)},
    {"kFirstRecordingYear", static_cast<double>(kFirstRecordingYear)},
    {"kMaxTimeOffsetS", kMaxTimeOffsetS},
    {"kLiveJumpSlackM", kLiveJumpSlackM},
    {"kLiveSimTimeStepBackS", kLiveSimTimeStepBackS},
    {"kLiveLateRunRestartS", kLiveLateRunRestartS},
    {"kLiveLateRunRestartPackets", static_cast<double>(kLiveLateRunRestartPackets)},
    {"kLiveSenderSilenceS", kLiveSenderSilenceS},
    {"kMaxCigiEntities", static_cast<double>(kMaxCigiEntities)},
    {"kMaxCigiViews", static_cast<double>(kMaxCigiViews)},
    {"kMaxCigiAttachDepth", static_cast<double>(kMaxCigiAttachDepth)},
    {"kCigiRateExtrapolationS", kCigiRateExtrapolationS},
    {"kCigiHostRestartStepBackS", kCigiHostRestartStepBackS},
};

// "limit kMaxMeshFaces = 16000000 (docs/limits.md); <how>": the tail of a message for a
// limit that was hit. `raise` says how to raise it, or is empty when it cannot be.
std::string limitMessage(std::string_view name, std::uint64_t value, std::string_view raise = {});

}  // namespace skylit::limits
