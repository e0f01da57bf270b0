// libFuzzer entry point for the trajectory loaders, built once per loader with
// SKYLIT_FUZZ_<LOADER> set (acmi, acmi_zip, igc, gpx, csv: the format is forced, so the
// loader sees every input; detect: detection first). An InputError is the expected
// outcome for bad input; anything else (a crash, a sanitizer report, another exception,
// a SKYLIT_CHECK) is a bug. Each loaded object is also interpolated at a few instants,
// since a loader must only hand on tracks the interpolator accepts. The zip target also
// wraps each input, as text, in a stored and in a deflated archive, so that the mutated
// text reaches the archive reader's success path and the text loader behind it (raw
// archive bytes rarely pass the CRC check), and the inflate cap is hit at random sizes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "../common/zip_util.h"
#include "base/error.h"
#include "sim/trajectory.h"
#include "sim/trajectory_interp.h"

using namespace skylit::sim;

namespace {

void exercise(std::string_view bytes, TrajectoryLoadOptions options) {
    // Stay under libFuzzer's RSS limit; a caller's smaller cap stands.
    options.maxInflatedBytes = std::min(options.maxInflatedBytes, std::size_t{64} << 20);
    Trajectory t = parseTrajectory(bytes, "fuzz", options);
    for (const auto& obj : t.objects) {
        TrajectoryInterpolator in(obj);
        double span = in.end().secondsSince(in.start());
        for (double u : {0.0, 0.25, 0.5, 0.77, 1.0}) (void)in.at(in.start().plusSeconds(u * span));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view bytes(reinterpret_cast<const char*>(data), size);
    TrajectoryLoadOptions options;
#if defined(SKYLIT_FUZZ_ACMI)
    options.format = TrajectoryFormat::AcmiText;
#elif defined(SKYLIT_FUZZ_ACMI_ZIP)
    options.format = TrajectoryFormat::AcmiZip;
#elif defined(SKYLIT_FUZZ_IGC)
    options.format = TrajectoryFormat::Igc;
#elif defined(SKYLIT_FUZZ_GPX)
    options.format = TrajectoryFormat::Gpx;
#elif defined(SKYLIT_FUZZ_CSV)
    // One input, every CSV map: the first byte picks which.
    if (bytes.empty()) return 0;
    static constexpr TrajectoryFormat kMaps[] = {TrajectoryFormat::CsvProject, TrajectoryFormat::CsvJsbsim,
                                                 TrajectoryFormat::CsvG1000, TrajectoryFormat::CsvOpenSky};
    options.format = kMaps[static_cast<unsigned char>(bytes[0]) % 4];
    bytes.remove_prefix(1);
#endif
    try {
        exercise(bytes, options);
    } catch (const skylit::InputError&) {
    }
#if defined(SKYLIT_FUZZ_ACMI_ZIP)
    for (const bool deflate : {false, true}) {
        const std::string zip = skylit::testing::zipOf("fuzz.txt.acmi", bytes, deflate);
        TrajectoryLoadOptions small = options;
        small.maxInflatedBytes = 1 + size % 4096 * 16;  // caps below and above the text's size
        try {
            exercise(zip, deflate ? options : small);
        } catch (const skylit::InputError&) {
        }
    }
#endif
    return 0;
}
