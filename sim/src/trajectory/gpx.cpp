// GPX 1.0 / 1.1 track loader (Topografix schema), parsed with pugixml. Each <trk> is one
// object; each <trkseg> after the first starts with a segment break (a loss of fix is
// never bridged). <ele> is tagged with TrajectoryLoadOptions::gpxElevationRef (MSL by the
// schema); where <geoidheight> is present it is added to give ellipsoid height. Points
// without <time> cannot be replayed and are dropped, counted. Routes and waypoints carry
// no timing and are not tracks: a file with only those fails.
#include <pugixml.hpp>

#include <cmath>
#include <cstring>

#include "trajectory/common.h"

namespace skylit::sim::traj {
namespace {

std::string_view localName(const char* name) {
    std::string_view n(name);
    auto colon = n.find(':');
    return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

pugi::xml_node child(pugi::xml_node parent, std::string_view name) {
    for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling()) {
        if (c.type() == pugi::node_element && localName(c.name()) == name) return c;
    }
    return {};
}

// Line numbers from byte offsets; the offsets asked for only grow, so this stays linear.
class LineIndex {
public:
    explicit LineIndex(std::string_view text) : text_(text) {}
    long lineAt(std::ptrdiff_t offset) {
        if (offset < 0) return 0;
        auto target = static_cast<std::size_t>(offset);
        if (target < pos_) {
            pos_ = 0;
            line_ = 1;
        }
        for (; pos_ < target && pos_ < text_.size(); ++pos_)
            if (text_[pos_] == '\n') ++line_;
        return line_;
    }
    long columnAt(std::ptrdiff_t offset) const {
        if (offset < 0) return 0;
        auto o = std::min(static_cast<std::size_t>(offset), text_.size());
        auto nl = text_.rfind('\n', o == 0 ? 0 : o - 1);
        return static_cast<long>(nl == std::string_view::npos ? o + 1 : o - nl);
    }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    long line_ = 1;
};

}  // namespace

void loadGpx(std::string_view text, LoadContext& ctx) {
    pugi::xml_document doc;
    pugi::xml_parse_result res = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
    LineIndex index(text);
    if (!res) {
        long line = index.lineAt(res.offset);
        ctx.fail(line, index.columnAt(res.offset), std::string("XML error: ") + res.description());
    }
    pugi::xml_node root = doc.document_element();
    if (!root || localName(root.name()) != "gpx")
        ctx.fail(0, 0, std::string("root element is <") + (root ? root.name() : "") + ">, not <gpx>");
    std::string_view version = root.attribute("version").value();
    if (version != "1.0" && version != "1.1")
        ctx.warn(1, "GPX version " + quoted(version) + " is neither 1.0 nor 1.1; read as 1.1");

    long trkCount = 0, points = 0, untimed = 0;
    AltitudeRef eleRef = ctx.options().gpxElevationRef;
    for (pugi::xml_node trk = root.first_child(); trk; trk = trk.next_sibling()) {
        if (trk.type() != pugi::node_element || localName(trk.name()) != "trk") continue;
        ctx.countObject(index.lineAt(trk.offset_debug()));
        TrajectoryObject obj;
        obj.id = std::to_string(++trkCount);
        if (pugi::xml_node nm = child(trk, "name")) obj.name = nm.child_value();
        bool firstSeg = true;
        for (pugi::xml_node seg = trk.first_child(); seg; seg = seg.next_sibling()) {
            if (seg.type() != pugi::node_element || localName(seg.name()) != "trkseg") continue;
            bool breakNext = !firstSeg;
            firstSeg = false;
            for (pugi::xml_node pt = seg.first_child(); pt; pt = pt.next_sibling()) {
                if (pt.type() != pugi::node_element || localName(pt.name()) != "trkpt") continue;
                ++points;
                long ln = index.lineAt(pt.offset_debug());
                auto lat = parseDouble(pt.attribute("lat").value());
                auto lon = parseDouble(pt.attribute("lon").value());
                if (!lat || !lon || std::fabs(*lat) > 90.0 || std::fabs(*lon) > 360.0) {
                    ctx.repair(RepairKind::InvalidFix, ln,
                               "trkpt lat=" + quoted(pt.attribute("lat").value()) +
                                   " lon=" + quoted(pt.attribute("lon").value()) +
                                   ": expected decimal degrees within ±90 and ±180");
                    continue;
                }
                pugi::xml_node tm = child(pt, "time");
                if (!tm) {
                    ++untimed;
                    ctx.repair(RepairKind::InvalidFix, ln, "trkpt without <time> dropped");
                    continue;
                }
                auto t = parseIsoInstant(tm.child_value());
                if (!t) {
                    ctx.repair(RepairKind::Malformed, index.lineAt(tm.offset_debug()),
                               "<time> " + quoted(tm.child_value()) + " is not ISO 8601");
                    continue;
                }
                TrajectorySample s;
                s.t = *t;
                s.latDeg = *lat;
                s.lonDeg = normaliseLonDeg(*lon);
                s.altRef = eleRef;
                if (pugi::xml_node ele = child(pt, "ele")) {
                    auto e = parseDouble(ele.child_value());
                    if (!e) {
                        ctx.repair(RepairKind::Malformed, ln,
                                   "<ele> " + quoted(ele.child_value()) + " is not a number");
                        continue;
                    }
                    s.heightM = *e;
                    if (pugi::xml_node gh = child(pt, "geoidheight"); gh && eleRef == AltitudeRef::Msl) {
                        if (auto g = parseDouble(gh.child_value())) {
                            s.heightM += *g;
                            s.altRef = AltitudeRef::Ellipsoid;
                        }
                    }
                } else {
                    ctx.repair(RepairKind::InvalidFix, ln, "trkpt without <ele> dropped");
                    continue;
                }
                s.segmentBreakBefore = breakNext;
                if (breakNext) ctx.repair(RepairKind::Gap, ln, "new <trkseg>: track split");
                breakNext = false;
                s.line = ln;
                ctx.countSample(ln);
                obj.samples.push_back(s);
            }
        }
        ctx.out().objects.push_back(std::move(obj));
    }
    if (trkCount == 0) {
        bool other = child(root, "rte") || child(root, "wpt");
        ctx.fail(0, 0,
                 other ? "has routes/waypoints only; expected a recorded track (<trk>)"
                       : "no <trk> element; expected a recorded track");
    }
    if (points > 0 && untimed == points)
        ctx.fail(0, 0,
                 std::to_string(untimed) + " of " + std::to_string(points) +
                     " track points have no <time>; cannot replay");
    if (eleRef == AltitudeRef::Msl)
        ctx.warn(
            0,
            "<ele> read as height above mean sea level (the GPX schema); converters such as GPSBabel may write barometric altitude there");
}

}  // namespace skylit::sim::traj
