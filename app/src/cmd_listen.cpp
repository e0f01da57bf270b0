// `skylit listen native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]] --out FILE.csv [--duration S]`:
// records a live FlightGear native-FDM stream as a trajectory CSV (the columns of `skylit
// trajectory sample`), so that a live flight can be replayed later, and prints the packet counters
// at the end. `skylit listen cigi:udp:[HOST:]PORT[,reply=ADDR:PORT] ...` does the same as a CIGI
// 3.3 image generator, one row per entity per host frame, replying Start of Frame at --ig-rate.
// The work is app::runListen and app::runListenCigi (app/live_input.h); this file is the
// command line.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/live_input.h"
#include "base/error.h"
#include "commands.h"

namespace skylit::app {

namespace {

struct ListenArgs {
    std::string spec;
    std::string out;
    double durationS = 0;
    double igRateHz = 60.0;
};

}  // namespace

void registerListenCommand(CLI::App& root, int& exitCode) {
    auto a = std::make_shared<ListenArgs>();
    auto* sub = root.add_subcommand(
        "listen",
        "Record a live stream as a trajectory CSV, from FlightGear's native FDM or from a\n"
        "CIGI host.\n"
        "native-fdm: FGNetFDM v24 or v25 over UDP. Each accepted packet is one row, stamped\n"
        "with its UTC receive time, with the columns of 'skylit trajectory sample' (load it\n"
        "back with 'skylit trajectory info FILE.csv'). Bad packets (wrong size, unknown version,\n"
        "NaN or out-of-range fields, late, duplicate, a jump, or from a foreign sender) are\n"
        "counted and dropped; the stream locks to its first sender (or from=ADDR) and restarts\n"
        "after a reset or reposition. Point FlightGear at it with:\n"
        "  fgfs --native-fdm=socket,out,60,127.0.0.1,PORT,udp   (docs/live-input.md)\n"
        "cigi: skylit is a CIGI 3.3 image generator. Every entity the host controls is one\n"
        "row per host frame (entity_id, host_frame and entity_type columns added; 'skylit\n"
        "trajectory info' lists each entity as an object, 'trajectory sample --object ID' picks\n"
        "one), stamped with the host frame's time. Start of Frame goes back to the host (or\n"
        "reply=ADDR:PORT, needed by a host that waits for it) at --ig-rate. Unsupported packet\n"
        "kinds are counted by id and skipped; malformed datagrams and packets are counted by\n"
        "reason (docs/cigi.md).\n"
        "Both bind 127.0.0.1 unless HOST is given, print their counters at the end, and stop\n"
        "after --duration seconds or on Ctrl-C.");
    sub->add_option("SPEC", a->spec,
                    "native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]] or "
                    "cigi:udp:[HOST:]PORT[,reply=ADDR:PORT][,from=ADDR[:PORT]] (HOST: the IPv4 "
                    "address to bind, 127.0.0.1 by default, 0.0.0.0 for all interfaces; from=: the "
                    "only sender taken; reply=: where CIGI Start of Frame goes, the host's own "
                    "address and port by default)")
        ->required();
    sub->add_option("--out", a->out, "the CSV file to write (replaced when it exists)")->required();
    auto* dur = sub->add_option("--duration", a->durationS, "stop after S seconds (default: run until Ctrl-C)");
    auto* igRate = sub->add_option("--ig-rate", a->igRateHz,
                                   "cigi only: Start of Frame datagrams per second, 1 to 1000 (default 60)");
    sub->footer(
        "\nExample:\n"
        "  skylit listen native-fdm:udp:5500 --out flight.csv --duration 600\n"
        "  skylit listen native-fdm:udp:0.0.0.0:5500,from=192.168.1.20 --out flight.csv\n"
        "                                           # fgfs on another host, nobody else\n"
        "  fgfs --native-fdm=socket,out,60,127.0.0.1,5500,udp   # in another shell\n"
        "  skylit listen cigi:udp:8004 --out ig.csv --duration 60   # a CIGI host sending to port 8004\n"
        "  skylit listen cigi:udp:0.0.0.0:8004,reply=192.168.1.20:8005 --out ig.csv\n"
        "                                           # a host on another machine, listening on 8005\n");
    sub->callback([a, dur, igRate, &exitCode] {
        ListenOptions o;
        o.spec = a->spec;
        o.out = a->out;
        if (dur->count() > 0) o.durationS = a->durationS;
        o.igRateHz = a->igRateHz;
        o.onBound = [&o](std::uint16_t port) {
            std::fprintf(stderr, "skylit listen: %s: listening on UDP port %u, writing %s\n", o.spec.c_str(),
                         static_cast<unsigned>(port), o.out.c_str());
        };
        if (o.spec.rfind("cigi:", 0) == 0) {
            const CigiListenResult r = runListenCigi(o);
            std::string ids;
            for (std::uint16_t id : r.entities) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
            std::printf("%s: %ld rows (%ld host frames) written to %s; entities %s\n%s", o.spec.c_str(), r.rows,
                        r.hostFrames, o.out.c_str(), ids.empty() ? "none" : ids.c_str(), r.summary.c_str());
            exitCode = 0;
            return;
        }
        if (igRate->count() > 0) throw InputError("--ig-rate: only for a cigi: spec");
        const ListenResult r = runListen(o);
        std::printf("%s: %ld rows written to %s\n%s; sender %s\n", o.spec.c_str(), r.rows, o.out.c_str(),
                    sim::describe(r.counters).c_str(), r.sender.empty() ? "none" : r.sender.c_str());
        exitCode = 0;
    });
}

}  // namespace skylit::app
