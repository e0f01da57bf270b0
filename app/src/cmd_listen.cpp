// `skylit listen native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]] --out FILE.csv [--duration S]`:
// records a live FlightGear native-FDM stream as a trajectory CSV (the columns of `skylit
// trajectory sample`), so that a live flight can be replayed later, and prints the packet counters
// at the end. The work is app::runListen (app/live_input.h); this file is the command line.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/live_input.h"
#include "commands.h"

namespace skylit::app {

namespace {

struct ListenArgs {
    std::string spec;
    std::string out;
    double durationS = 0;
};

}  // namespace

void registerListenCommand(CLI::App& root, int& exitCode) {
    auto a = std::make_shared<ListenArgs>();
    auto* sub = root.add_subcommand(
        "listen",
        "Record a live FlightGear native-FDM stream (FGNetFDM v24 or v25 over UDP) as a\n"
        "trajectory CSV. Each accepted packet is one row, stamped with its UTC receive time,\n"
        "with the columns of 'skylit trajectory sample' (load it back with 'skylit trajectory\n"
        "info FILE.csv'). Bad packets (wrong size, unknown version, NaN or out-of-range fields,\n"
        "late, duplicate, a jump, or from a foreign sender) are counted and dropped; the stream\n"
        "locks to its first sender (or from=ADDR) and restarts after a reset or reposition; the\n"
        "counters are printed at the end. Binds 127.0.0.1 unless HOST is given. Stops after\n"
        "--duration seconds or on Ctrl-C.\n"
        "Point FlightGear at it with: fgfs --native-fdm=socket,out,60,127.0.0.1,PORT,udp\n"
        "See docs/live-input.md.");
    sub->add_option("SPEC", a->spec,
                    "native-fdm:udp:[HOST:]PORT[,from=ADDR[:PORT]] (HOST: the IPv4 address to "
                    "bind, 127.0.0.1 by default, 0.0.0.0 for all interfaces; ADDR: the only "
                    "sender taken)")
        ->required();
    sub->add_option("--out", a->out, "the CSV file to write (replaced when it exists)")->required();
    auto* dur = sub->add_option("--duration", a->durationS, "stop after S seconds (default: run until Ctrl-C)");
    sub->footer(
        "\nExample:\n"
        "  skylit listen native-fdm:udp:5500 --out flight.csv --duration 600\n"
        "  skylit listen native-fdm:udp:0.0.0.0:5500,from=192.168.1.20 --out flight.csv\n"
        "                                           # fgfs on another host, nobody else\n"
        "  fgfs --native-fdm=socket,out,60,127.0.0.1,5500,udp   # in another shell\n");
    sub->callback([a, dur, &exitCode] {
        ListenOptions o;
        o.spec = a->spec;
        o.out = a->out;
        if (dur->count() > 0) o.durationS = a->durationS;
        o.onBound = [&o](std::uint16_t port) {
            std::fprintf(stderr, "skylit listen: %s: listening on UDP port %u, writing %s\n", o.spec.c_str(),
                         static_cast<unsigned>(port), o.out.c_str());
        };
        const ListenResult r = runListen(o);
        std::printf("%s: %ld rows written to %s\n%s; sender %s\n", o.spec.c_str(), r.rows, o.out.c_str(),
                    sim::describe(r.counters).c_str(), r.sender.empty() ? "none" : r.sender.c_str());
        exitCode = 0;
    });
}

}  // namespace skylit::app
