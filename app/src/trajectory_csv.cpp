// The trajectory CSV row writer shared by `skylit trajectory sample` and `skylit listen`
// (app/trajectory_csv.h).
#include "app/trajectory_csv.h"

#include <string>

namespace skylit::app {

void writeTrajectoryCsvRow(std::FILE* out, const sim::Instant& t, const std::optional<sim::TrajectoryState>& st,
                           std::string_view tail) {
    const std::string ts = t.toIso8601Utc(6);
    if (!st) {
        std::fprintf(out, "%s,,,,,,,,,,,,,%.*s\n", ts.c_str(), static_cast<int>(tail.size()), tail.data());
        return;
    }
    std::fprintf(out, "%s,%.9f,%.9f,%.3f,", ts.c_str(), st->position.latDeg, st->position.lonDeg, st->position.heightM);
    if (st->hasAttitude) {
        const auto& a = st->nedFromBodyHpr;
        const auto& q = st->ecefFromBody;
        std::fprintf(out, "%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f,", a.headingDeg, a.pitchDeg, a.rollDeg, q.w, q.x, q.y,
                     q.z);
    } else {
        std::fputs(",,,,,,,", out);
    }
    std::fprintf(out, "%.3f,%.3f,%.3f%.*s\n", st->ecefM.x, st->ecefM.y, st->ecefM.z, static_cast<int>(tail.size()),
                 tail.data());
}

}  // namespace skylit::app
