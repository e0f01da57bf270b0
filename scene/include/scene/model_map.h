// Which model a recorded object is drawn with: a table of rules from an object's ACMI
// `Type` tags (and its `Name` where the type alone does not tell a fighter from an
// airliner) to a model file and scale, or to "not drawn" (bullseyes, waypoints and other
// navaids, aerodromes). The table is built in (builtinModelRules(): the shipped models of
// models/, by file name) and a scene file puts its own rules before it ([[models.map]],
// config/README.md): the first rule that matches wins, and an object no rule matches keeps
// its [[objects]] entry's own model and scale. An object of an IGC file is matched as
// "Air+FixedWing+Glider" (IGC is the gliding flight recorder's format; its own type
// field holds the glider's make). ACMI's
// `Color=` tints the material (acmiTint).
//
// The same table maps a CIGI host's entity types (Entity Control's 16-bit, host-defined
// entity type, docs/cigi.md) to models: a rule with `cigi_types` stands for those types
// and for no recorded object, and a rule without them for no CIGI entity. There is no
// built-in CIGI table: entity type numbers are each host's own (one host's 1001 is another's
// tanker), so only the scene file can say what they are. A type no rule holds keeps the
// [[objects]] entry's own model and scale, as an unmatched recorded object does.
// Everything here is plain matching: no file is read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "sim/trajectory.h"

namespace skylit::scene {

// One rule. `type` is a set of '+'-separated tags that the object's Type must all hold, in
// any order, compared without case ("Air+FixedWing" matches "Air+FixedWing+Heavy"; empty
// matches every object). `name` is one or more globs separated by '|', each matching the
// whole Name without case, '*' standing for any run of characters ("F-15*|F/A-18*");
// empty matches every name. `kind` names what the rule stands for in reports ("fighter",
// "navaid"): a built-in rule's own word, a scene file's rule the model file's stem.
// An inclusive range of CIGI entity types, first <= last.
struct CigiTypeRange {
    std::uint16_t first = 0, last = 0;
    bool operator==(const CigiTypeRange&) const = default;
};

struct ModelRule {
    std::string type;
    std::string name;
    // Built in: a file name in ModelsConfig::dir; a scene file's: resolved; empty: not drawn.
    std::filesystem::path model;
    double scale = 1.0;  // model units to metres
    std::string kind;
    std::string where;     // "built-in", or "file:line" of the scene file's entry, for messages
    bool builtin = false;  // model is a file name in ModelsConfig::dir
    // A CIGI rule (cigi_type in the scene file): the entity types it stands for, in the
    // file's order; such a rule has no type or name and matches no recorded object.
    std::vector<CigiTypeRange> cigiTypes;
    bool drawn() const { return !model.empty(); }
    bool forCigi() const { return !cigiTypes.empty(); }
};

struct ModelsConfig {
    std::vector<ModelRule> rules;  // the scene file's [[models.map]], in file order
    bool builtin = true;           // the built-in table after them
    // Where built-in rules find their files; empty: the folder of the [[objects]] entry's
    // own model (config/*.toml name ../models/airliner.obj, so the shipped models are found).
    std::filesystem::path dir;
    bool tint = true;  // ACMI Color= replaces the material's colour (acmiTint)
};

// The built-in table, in the order it is tried.
const std::vector<ModelRule>& builtinModelRules();

// Does the object's Type hold every tag of `pattern`? Tags compare without ASCII case.
bool typeMatches(std::string_view pattern, std::string_view type);
// Does `name` match one of the '|'-separated globs of `pattern` (see ModelRule)? Linear in
// the lengths times the number of '*' (a greedy matcher that backtracks to the last '*'
// only), so a hostile name or pattern costs no more than that.
bool nameMatches(std::string_view pattern, std::string_view name);

// The rule that decides object `object` of a recording in `format`: the scene's rules
// (those without cigiTypes), then (if builtin) the built-in ones; nullptr when none
// matches (the object keeps its entry's model).
const ModelRule* chooseModelRule(const ModelsConfig& models, const sim::TrajectoryObject& object,
                                 sim::TrajectoryFormat format);

// Does one of the rule's cigiTypes ranges hold entity type `type`? (false for a rule
// without cigiTypes)
bool cigiTypeMatches(const ModelRule& rule, std::uint16_t type);
// The index in models.rules of the first CIGI rule that holds entity type `type`; nullopt
// when none does (the entity's object keeps its entry's model). Linear in the rules and
// their ranges (at most kMaxModelRules * kMaxModelCigiTypeRanges); no allocation.
std::optional<std::size_t> chooseCigiModelRule(const ModelsConfig& models, std::uint16_t type);

// The livery colour (linear RGB) for an ACMI Color= value (Red, Orange, Yellow, Green,
// Cyan, Blue, Violet, Grey, Black, White, any case); nullopt for anything else, which
// leaves the material as it is.
std::optional<glm::vec3> acmiTint(std::string_view colour);

}  // namespace skylit::scene
