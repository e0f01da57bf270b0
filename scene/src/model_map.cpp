// The model table: the built-in rules (which shipped model each kind of recorded object
// is drawn with), the Type and Name matchers, and ACMI's livery colours. The rules follow
// Tacview's object-type tags (its "Object Types" reference: Air, Ground, Sea, Weapon,
// Projectile, Misc, Navaid; FixedWing, Rotorcraft, Watercraft, AircraftCarrier, Missile,
// Shell, Decoy, Flare, Chaff, Bullseye, Aerodrome, Human, Parachutist ...), most specific
// first; the names that tell a fighter from a transport are DCS's and Tacview's spellings
// of common types.
#include "scene/model_map.h"

#include <cctype>

namespace skylit::scene {

namespace {

char lower(char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

bool equalNoCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (lower(a[i]) != lower(b[i])) return false;
    return true;
}

// Calls fn on each part of s between separators (empty parts included).
template <typename Fn>
bool anyPart(std::string_view s, char sep, Fn fn) {
    std::size_t start = 0;
    while (true) {
        const std::size_t end = s.find(sep, start);
        if (fn(s.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start))) return true;
        if (end == std::string_view::npos) return false;
        start = end + 1;
    }
}

// One glob against the whole name, '*' any run, without case: the greedy matcher that
// remembers only the last '*' (O(|glob| * |name|) at worst, linear without '*').
bool globMatches(std::string_view glob, std::string_view name) {
    std::size_t g = 0, n = 0, starG = std::string_view::npos, starN = 0;
    while (n < name.size()) {
        if (g < glob.size() && glob[g] == '*') {
            starG = g++;
            starN = n;
        } else if (g < glob.size() && lower(glob[g]) == lower(name[n])) {
            ++g;
            ++n;
        } else if (starG != std::string_view::npos) {
            g = starG + 1;
            n = ++starN;
        } else {
            return false;
        }
    }
    while (g < glob.size() && glob[g] == '*') ++g;
    return g == glob.size();
}

ModelRule rule(const char* type, const char* name, const char* model, double scale, const char* kind) {
    ModelRule r;
    r.type = type;
    r.name = name;
    r.model = model;
    r.scale = scale;
    r.kind = kind;
    r.where = "built-in";
    r.builtin = true;
    return r;
}

}  // namespace

bool typeMatches(std::string_view pattern, std::string_view type) {
    return !anyPart(pattern, '+', [&](std::string_view want) {
        if (want.empty()) return false;  // "" and stray '+' ask for nothing
        return !anyPart(type, '+', [&](std::string_view have) { return equalNoCase(want, have); });
    });
}

bool nameMatches(std::string_view pattern, std::string_view name) {
    if (pattern.empty()) return true;
    return anyPart(pattern, '|', [&](std::string_view glob) { return globMatches(glob, name); });
}

const std::vector<ModelRule>& builtinModelRules() {
    // Kept from the formatter: one rule a line reads as the table it is.
    // clang-format off
    static const std::vector<ModelRule> rules = {
        rule("Navaid", "", "", 1.0, "navaid"),          // bullseyes, waypoints, TACAN beacons
        rule("Aerodrome", "", "", 1.0, "aerodrome"),
        rule("Misc+Decoy", "", "marker.obj", 1.0, "decoy"),  // flares, chaff
        rule("Projectile", "", "marker.obj", 1.0, "projectile"),  // shells, bullets
        rule("Misc+Shrapnel", "", "marker.obj", 1.0, "debris"),
        rule("Misc+Container", "", "marker.obj", 1.0, "container"),  // drop tanks, pods
        rule("Human", "", "marker.obj", 1.0, "human"),  // parachutists, infantry (before Air: parachutists are Air too)
        rule("Weapon", "", "missile.obj", 1.0, "missile"),  // missiles, rockets, bombs, torpedoes
        rule("Air+Rotorcraft", "", "helicopter.obj", 1.0, "helicopter"),
        rule("Glider", "", "glider.obj", 1.0, "glider"),
        rule("Air+FixedWing", "ASK*|ASW*|ASG*|ASH*|Discus*|Duo Discus*|DG-*|Ventus*|Nimbus*|Arcus*|Janus*|Grob G10*|"
                              "Twin Astir*|Astir*|Pegase*|Jantar*|Glider*|Sailplane*", "glider.obj", 1.0, "glider"),
        rule("Air+FixedWing", "F-14*|F-15*|F/A-18*|FA-18*|F-18*|F-4*|F-5*|F-22*|F-117*|A-10*|AV-8*|Su-2*|Su-3*|Su-5*|"
                              "MiG-23*|MiG-25*|MiG-27*|MiG-29*|MiG-31*|J-11*|J-15*|Tornado*|Jaguar*|Hornet*|Eagle*|"
                              "Tomcat*|Flanker*|Fulcrum*", "fighter.obj", 1.0, "fighter"),
        rule("Air+FixedWing", "F-16*|F-35*|JF-17*|J-10*|J-20*|Mirage*|M-2000*|Rafale*|Typhoon*|Eurofighter*|Gripen*|"
                              "JAS*39*|AJS*37*|Viggen*|Kfir*|MiG-15*|MiG-19*|MiG-21*|L-39*|Hawk*|Alpha*Jet*|"
                              "C-101*|M-346*|T-38*|T-45*|Harrier*|Viper*", "fighter-delta.obj", 1.0, "fighter"),
        rule("Air+FixedWing", "Cessna*|C-172*|C172*|C-152*|C152*|C182*|Piper*|PA-*|Yak-52*|Yak-18*|Christen*|Extra*|"
                              "DR400*|Robin*|*Cub*|Beech*|Bonanza*|DA20*|DA40*|DA42*|SR20*|SR22*|Cirrus*|TB-*|"
                              "Tecnam*|Pilatus PC-*|PC-*", "light-aircraft.obj", 1.0, "light aircraft"),
        rule("Air+FixedWing", "", "airliner.obj", 1.0, "airliner"),  // transports, tankers, bombers and the unknown
        rule("Sea+AircraftCarrier", "", "ship.obj", 2.5, "carrier"),  // 325 m
        rule("Sea", "", "ship.obj", 1.0, "ship"),
        rule("Ground", "", "ground-vehicle.obj", 1.0, "ground vehicle"),
    };
    // clang-format on
    return rules;
}

const ModelRule* chooseModelRule(const ModelsConfig& models, const sim::TrajectoryObject& object,
                                 sim::TrajectoryFormat format) {
    // IGC is the gliding flight recorder's format; its type field (HFGTY) is the glider's
    // make ("ASK-21", "NKN"), not a Tacview tag. (Both arms are views: a ternary of a
    // literal and a std::string would make a temporary and leave the view dangling.)
    const std::string_view type = format == sim::TrajectoryFormat::Igc ? std::string_view("Air+FixedWing+Glider")
                                                                       : std::string_view(object.type);
    auto first = [&](const std::vector<ModelRule>& rules) -> const ModelRule* {
        for (const ModelRule& r : rules)
            if (!r.forCigi() && typeMatches(r.type, type) && nameMatches(r.name, object.name)) return &r;
        return nullptr;
    };
    if (const ModelRule* r = first(models.rules)) return r;
    return models.builtin ? first(builtinModelRules()) : nullptr;
}

bool cigiTypeMatches(const ModelRule& rule, std::uint16_t type) {
    for (const CigiTypeRange& r : rule.cigiTypes)
        if (type >= r.first && type <= r.last) return true;
    return false;
}

std::optional<std::size_t> chooseCigiModelRule(const ModelsConfig& models, std::uint16_t type) {
    for (std::size_t i = 0; i < models.rules.size(); ++i)
        if (cigiTypeMatches(models.rules[i], type)) return i;
    return std::nullopt;
}

std::optional<glm::vec3> acmiTint(std::string_view colour) {
    // Tacview's coalition colours, kept light enough that a tinted aircraft still shows
    // its shading against the sky (a saturated dark blue reads as a silhouette).
    // Kept from the formatter: a colour table.
    // clang-format off
    static const struct { const char* name; glm::vec3 rgb; } kColours[] = {
        {"Red", {0.82f, 0.22f, 0.16f}},   {"Orange", {0.90f, 0.45f, 0.12f}}, {"Yellow", {0.90f, 0.80f, 0.25f}},
        {"Green", {0.25f, 0.65f, 0.25f}}, {"Cyan", {0.25f, 0.70f, 0.80f}},   {"Blue", {0.30f, 0.45f, 0.88f}},
        {"Violet", {0.58f, 0.30f, 0.78f}}, {"Grey", {0.55f, 0.55f, 0.57f}},  {"Black", {0.10f, 0.10f, 0.10f}},
        {"White", {0.90f, 0.90f, 0.90f}},
    };
    // clang-format on
    for (const auto& c : kColours)
        if (equalNoCase(colour, c.name)) return c.rgb;
    return std::nullopt;
}

}  // namespace skylit::scene
