// libFuzzer target for the native-FDM packet parser and the live pose buffer: the input is
// cut into datagrams (a 2-byte big-endian length before each), each parsed with
// sim::parseNetFdm and, when valid, pushed into a LivePoseBuffer at a receive time taken
// from the input, then sampled. Nothing may crash, read out of bounds or trip UBSan, and
// every pose sampled must be finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "sim/live_pose.h"
#include "sim/net_fdm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    skylit::sim::LivePoseOptions opt;
    opt.capacity = 8;
    skylit::sim::LivePoseBuffer buf(opt);
    std::int64_t t = 0;
    std::size_t at = 0;
    while (at + 2 <= size) {
        const std::size_t len = (std::size_t{data[at]} << 8 | data[at + 1]) % 1024;
        at += 2;
        const std::size_t n = len < size - at ? len : size - at;
        const auto parsed = skylit::sim::parseNetFdm(std::span<const std::uint8_t>(data + at, n));
        at += n;
        t += 1'000'000 + static_cast<std::int64_t>(n) * 10'000;
        if (!parsed.packet) continue;
        (void)buf.push(*parsed.packet, t);
        for (std::int64_t dt : {0LL, 30'000'000LL, 60'000'000LL, 400'000'000LL}) {
            const auto pose = buf.sample(t + dt);
            if (pose && !(std::isfinite(pose->ecefM.x) && std::isfinite(pose->ecefM.y) &&
                          std::isfinite(pose->ecefM.z) && std::isfinite(pose->ecefFromBody.w)))
                std::abort();
        }
    }
    return 0;
}
