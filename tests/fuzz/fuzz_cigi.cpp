// libFuzzer target for the CIGI codec and the IG session (docs/cigi.md): the input is cut
// into datagrams (a 2-byte big-endian length before each), each decoded with
// sim::cigi::decode and applied to a cigi::Session at a receive time taken from the input,
// which is then sampled; and the whole input read as a Start of Frame, re-encoded and read
// back. Nothing may crash, read out of bounds or trip UBSan; a decode may not return more
// entries than the datagram has 8-byte blocks; the entity table may not pass its bound;
// every pose sampled must be finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "sim/cigi.h"
#include "sim/cigi_session.h"

namespace cigi = skylit::sim::cigi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cigi::SessionOptions opt;
    opt.maxEntities = 32;  // small, so that the fuzzer reaches the bound
    opt.maxViews = 8;
    opt.poseCapacity = 4;
    cigi::Session session(opt);
    std::int64_t t = 1'700'000'000'000'000'000;
    std::size_t at = 0;
    while (at + 2 <= size) {
        const std::size_t len = (std::size_t{data[at]} << 8 | data[at + 1]);
        at += 2;
        const std::size_t n = len < size - at ? len : size - at;
        const std::span<const std::uint8_t> datagram(data + at, n);
        at += n;
        const cigi::Decoded d = cigi::decode(datagram);
        if (d.igControl) {
            if ((1 + d.packets.size() + d.dropped.size() + d.unsupported.size()) * 8 > n) std::abort();
        } else if (!cigi::dropsDatagram(d.datagramDrop)) {
            std::abort();
        }
        t += 1'000'000 + static_cast<std::int64_t>(n) * 10'000;
        session.apply(d, t);
        if (session.entityCount() > opt.maxEntities || session.views().size() > opt.maxViews) std::abort();
        for (std::int64_t dt : {0LL, 30'000'000LL, 60'000'000LL, 3'000'000'000LL}) {
            for (const auto& p : session.sample(t + dt)) {
                if (!(std::isfinite(p.ecefM.x) && std::isfinite(p.ecefM.y) && std::isfinite(p.ecefM.z) &&
                      std::isfinite(p.ecefFromBody.w) && std::isfinite(p.position.latDeg)))
                    std::abort();
            }
        }
    }
    if (const auto sof = cigi::decodeStartOfFrame(std::span<const std::uint8_t>(data, size))) {
        const auto again = cigi::decodeStartOfFrame(cigi::encodeStartOfFrame(*sof, std::endian::little));
        if (!again || again->igFrame != sof->igFrame || again->lastHostFrame != sof->lastHostFrame) std::abort();
    }
    return 0;
}
