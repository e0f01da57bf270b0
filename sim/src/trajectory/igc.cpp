// IGC flight recorder loader (FAI Technical Specification, Appendix A). Reads B fixes at
// their fixed columns, the I record's extensions (LAD/LOD add a digit to the minutes and
// are applied), the date from HFDTE in both the old and the `HFDTEDATE:DDMMYY,NN` form,
// and the GNSS altitude datum from HFALG. B times carry no date: a step from after 23:00
// to before 01:00 is the UTC midnight rollover (one day added); any other backward step is
// left for the common rules to drop. Each A record starts a separate flight (PING.IGC
// joins fifteen). V fixes at 0°N 0°E are dropped; other V fixes are kept and flagged. A
// GNSS altitude of 0 (or above 20 km) means "none": that fix falls back to pressure
// altitude, tagged as such.
#include <cmath>

#include "trajectory/common.h"

namespace skylit::sim::traj {
namespace {

struct Extension {
    int start = 0, finish = 0;  // 1-based, inclusive
};

struct Flight {
    TrajectoryObject obj;
    std::optional<int> year, month, day;
    int dayOffset = 0;
    double lastSecOfDay = -1;
    bool anyFix = false;
    bool warnedNoDate = false;
    std::optional<AltitudeRef> gnssRef;
    long aLine = 0;
    std::size_t recordLength = 35;  // what the I record requires
    std::optional<Extension> lad, lod;
};

}  // namespace

void loadIgc(std::string_view text, LoadContext& ctx) {
    text = stripBom(text);
    LineReader reader(text);
    std::string_view raw;
    std::vector<Flight> flights;
    long bCount = 0, gnssZeroFallback = 0, rollovers = 0;
    bool sawA = false;
    auto current = [&]() -> Flight& {
        if (flights.empty()) flights.emplace_back();
        return flights.back();
    };
    while (reader.next(raw)) {
        long ln = reader.lineNumber();
        std::string_view line = trim(raw);
        if (line.empty()) continue;
        char rec = line[0];
        if (rec == 'A') {
            // A new recording: a new flight once the current one has fixes.
            if (flights.empty() || flights.back().anyFix || flights.back().aLine != 0) {
                ctx.countObject(ln);
                flights.emplace_back();
            }
            flights.back().aLine = ln;
            sawA = true;
            continue;
        }
        Flight& f = current();
        if (rec == 'H') {
            std::string_view h = line.size() >= 5 ? line.substr(2, 3) : std::string_view{};
            if (h == "DTE") {
                std::string_view v = line.substr(5);
                if (startsWith(v, "DATE:")) v.remove_prefix(5);
                auto dd = parseDigits(v, 0, 2), mm = parseDigits(v, 2, 2), yy = parseDigits(v, 4, 2);
                int year = yy ? (*yy >= 93 ? 1900 + *yy : 2000 + *yy) : 0;
                if (!dd || !mm || !yy || *mm < 1 || *mm > 12 || *dd < 1 || *dd > daysInMonth(year, *mm)) {
                    ctx.repair(RepairKind::Malformed, ln,
                               "date header " + quoted(line) + ": expected HFDTEDDMMYY or HFDTEDATE:DDMMYY[,NN]");
                    continue;
                }
                // A fresh date header mid-flight (written by some loggers at midnight)
                // replaces the running rollover count.
                f.year = year;
                f.month = *mm;
                f.day = *dd;
                f.dayOffset = 0;
                f.lastSecOfDay = -1;
            } else if (h == "ALG") {
                std::string_view v = line.substr(5);
                auto colon = v.find(':');
                if (colon != std::string_view::npos) v = v.substr(colon + 1);
                v = trim(v);
                if (iequals(v, "GEO") || iequals(v, "MSL")) f.gnssRef = AltitudeRef::Msl;
                else if (iequals(v, "ELL")) f.gnssRef = AltitudeRef::Ellipsoid;
                else if (iequals(v, "NIL")) {
                } else ctx.warn(ln, "unknown GNSS altitude datum " + quoted(v) + "; assuming MSL");
            } else if (h == "GTY") {
                auto colon = line.find(':');
                f.obj.type = std::string(
                    trim(colon == std::string_view::npos ? line.substr(5) : line.substr(colon + 1)));
            }
            continue;
        }
        if (rec == 'I') {
            auto n = parseDigits(line, 1, 2);
            if (!n || line.size() < 3 + static_cast<std::size_t>(*n) * 7) {
                ctx.repair(RepairKind::Malformed, ln,
                           "I record " + quoted(line) + ": expected INN followed by NN x SSFFCCC; extensions ignored");
                continue;
            }
            f.recordLength = 35;
            f.lad.reset();
            f.lod.reset();
            for (int i = 0; i < *n; ++i) {
                std::size_t p = 3 + static_cast<std::size_t>(i) * 7;
                auto s = parseDigits(line, p, 2), e = parseDigits(line, p + 2, 2);
                std::string_view code = line.substr(p + 4, 3);
                if (!s || !e || *s < 36 || *e < *s) {
                    ctx.repair(RepairKind::Malformed, ln,
                               "I record extension " + quoted(line.substr(p, 7)) +
                                   ": expected start and finish columns from 36 on");
                    continue;
                }
                f.recordLength = std::max(f.recordLength, static_cast<std::size_t>(*e));
                if (code == "LAD") f.lad = Extension{*s, *e};
                if (code == "LOD") f.lod = Extension{*s, *e};
            }
            continue;
        }
        if (rec != 'B') continue;  // C, D, E, F, G, J, K, L: nothing the replay needs
        ++bCount;
        if (line.size() != f.recordLength && !(line.size() > f.recordLength && f.recordLength == 35)) {
            ctx.repair(RepairKind::Malformed, ln,
                       "B record is " + std::to_string(line.size()) + " characters but the I record needs " +
                           std::to_string(f.recordLength) + "; fix skipped");
            continue;
        }
        auto hh = parseDigits(line, 1, 2), mi = parseDigits(line, 3, 2), ss = parseDigits(line, 5, 2);
        if (!hh || !mi || !ss || *hh > 23 || *mi > 59 || *ss > 59) {
            ctx.repair(RepairKind::Malformed, ln, "bad time " + quoted(line.substr(1, 6)) + " (expected HHMMSS)");
            continue;
        }
        auto latD = parseDigits(line, 7, 2), latM = parseDigits(line, 9, 5);
        char ns = line[14];
        if (!latD || !latM || (ns != 'N' && ns != 'S') || *latM >= 60000 || *latD > 90) {
            ctx.repair(RepairKind::Malformed, ln,
                       "bad latitude " + quoted(line.substr(7, 8)) + " (expected DDMMmmm + N/S)");
            continue;
        }
        auto lonD = parseDigits(line, 15, 3), lonM = parseDigits(line, 18, 5);
        char ew = line[23];
        if (!lonD || !lonM || (ew != 'E' && ew != 'W') || *lonM >= 60000 || *lonD > 180) {
            ctx.repair(RepairKind::Malformed, ln,
                       "bad longitude " + quoted(line.substr(15, 9)) + " (expected DDDMMmmm + E/W)");
            continue;
        }
        char validity = line[24];
        if (validity != 'A' && validity != 'V') {
            ctx.repair(RepairKind::Malformed, ln, "bad validity " + quoted(line.substr(24, 1)) + " (expected A or V)");
            continue;
        }
        auto pAlt = parseInt(line.substr(25, 5)), gAlt = parseInt(line.substr(30, 5));
        if (!pAlt || !gAlt) {
            ctx.repair(RepairKind::Malformed, ln,
                       "bad altitudes " + quoted(line.substr(25, 10)) +
                           " (expected 5-digit pressure and GNSS altitudes in m)");
            continue;
        }
        double latMin = *latM / 1000.0, lonMin = *lonM / 1000.0;
        auto extraDigits = [&](const std::optional<Extension>& e, double& minutes) {
            if (!e) return true;
            auto n = static_cast<std::size_t>(e->finish - e->start + 1);
            auto d = parseDigits(line, static_cast<std::size_t>(e->start - 1), n);
            if (!d) return false;
            minutes += *d / (1000.0 * std::pow(10.0, static_cast<double>(n)));
            return true;
        };
        if (!extraDigits(f.lad, latMin) || !extraDigits(f.lod, lonMin)) {
            ctx.repair(RepairKind::Malformed, ln, "bad LAD/LOD extension digits; fix skipped");
            continue;
        }
        double lat = (*latD + latMin / 60.0) * (ns == 'S' ? -1 : 1);
        double lon = (*lonD + lonMin / 60.0) * (ew == 'W' ? -1 : 1);
        if (std::fabs(lat) > 90.0 || std::fabs(lon) > 180.0) {
            ctx.repair(RepairKind::InvalidFix, ln, "position out of range");
            continue;
        }
        if (validity == 'V' && *latD == 0 && *latM == 0 && *lonD == 0 && *lonM == 0) {
            ctx.repair(RepairKind::InvalidFix, ln, "fix at 0°N 0°E with validity V dropped");
            continue;
        }
        // Time of day to an instant: the flight's date, plus any midnight rollovers.
        double secOfDay = *hh * 3600.0 + *mi * 60.0 + *ss;
        if (f.lastSecOfDay >= 0 && secOfDay < f.lastSecOfDay && f.lastSecOfDay >= 23 * 3600.0 && secOfDay < 3600.0) {
            ++f.dayOffset;
            ++rollovers;
            ctx.warn(ln, "UTC midnight rollover; date advanced by one day");
        }
        f.lastSecOfDay = secOfDay;
        Instant dayStart;
        if (f.year) {
            // The calendar day after the rollovers, so that a leap second at the end of
            // the header's day does not shift every later fix by one second.
            int y = 0, mo = 0, d = 0;
            civilFromDays(daysFromCivil(*f.year, *f.month, *f.day) + f.dayOffset, y, mo, d);
            auto d0 = utcInstant(y, mo, d, 0, 0, 0.0);
            if (!d0) ctx.fail(ln, 0, "flight date out of the supported range");
            dayStart = *d0;
        } else {
            if (!f.warnedNoDate) {
                f.warnedNoDate = true;
                ctx.warn(ln, "no HFDTE before the first fix; times are relative, counted from 2000-01-01");
                ctx.out().timeIsRelative = true;
            }
            const std::optional<Instant> d0 = ctx.sampleTime(relativeTimeOrigin(), f.dayOffset * 86400.0, ln);
            if (!d0) continue;
            dayStart = *d0;
        }
        TrajectorySample s;
        const std::optional<Instant> t = ctx.sampleTime(dayStart, secOfDay, ln);
        if (!t) continue;
        s.t = *t;
        s.latDeg = lat;
        s.lonDeg = normaliseLonDeg(lon);
        bool gnssMissing = *gAlt == 0 || *gAlt > 20000;
        if (!gnssMissing) {
            s.heightM = static_cast<double>(*gAlt);
            s.altRef = f.gnssRef.value_or(AltitudeRef::Msl);
        } else {
            s.heightM = static_cast<double>(*pAlt);
            s.altRef = AltitudeRef::PressureIsa;
            ++gnssZeroFallback;
        }
        s.valid = validity == 'A';
        if (!s.valid) ctx.repair(RepairKind::Flagged, ln, "fix with validity V kept and flagged");
        s.line = ln;
        ctx.countSample(ln);
        f.obj.samples.push_back(s);
        f.anyFix = true;
    }
    if (bCount == 0) ctx.fail(0, 0, "no B (fix) records");
    long used = 0;
    for (std::size_t i = 0; i < flights.size(); ++i) {
        Flight& f = flights[i];
        if (!f.anyFix) continue;
        if (!f.gnssRef) {
            ctx.warn(f.aLine, "GNSS altitude reference not declared (no HFALG); assuming MSL");
        }
        f.obj.id = std::to_string(++used);
        ctx.out().objects.push_back(std::move(f.obj));
    }
    if (used > 1)
        ctx.warn(0, "file contains " + std::to_string(used) + " recordings (A records); loaded as separate flights");
    if (gnssZeroFallback > 0)
        ctx.warn(0, std::to_string(gnssZeroFallback) +
                        " fixes have no GNSS altitude (0 or above 20 km); pressure altitude (ISA) used there");
    (void)sawA;
    (void)rollovers;
}

}  // namespace skylit::sim::traj
