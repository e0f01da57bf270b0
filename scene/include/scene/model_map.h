// Which model a recorded object is drawn with: a table of rules from an object's ACMI
// `Type` tags (and its `Name` where the type alone does not tell a fighter from an
// airliner) to a model file and scale, or to "not drawn" (bullseyes, waypoints and other
// navaids, aerodromes). The table is built in (builtinModelRules(): the shipped models of
// models/, by file name) and a scene file puts its own rules before it ([[models.map]],
// config/README.md): the first rule that matches wins, and an object no rule matches keeps
// its [[objects]] entry's own model and scale. An object of an IGC file is matched as
// "Air+FixedWing+Glider" (IGC is the gliding flight recorder's format; its own type
// field holds the glider's make). ACMI's
// `Color=` tints the material (acmiTint). Everything here is plain string matching: no
// file is read.
#pragma once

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
struct ModelRule {
    std::string type;
    std::string name;
    // Built in: a file name in ModelsConfig::dir; a scene file's: resolved; empty: not drawn.
    std::filesystem::path model;
    double scale = 1.0;  // model units to metres
    std::string kind;
    std::string where;     // "built-in", or "file:line" of the scene file's entry, for messages
    bool builtin = false;  // model is a file name in ModelsConfig::dir
    bool drawn() const { return !model.empty(); }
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

// The rule that decides object `object` of a recording in `format`: the scene's rules,
// then (if builtin) the built-in ones; nullptr when none matches (the object keeps its
// entry's model).
const ModelRule* chooseModelRule(const ModelsConfig& models, const sim::TrajectoryObject& object,
                                 sim::TrajectoryFormat format);

// The livery colour (linear RGB) for an ACMI Color= value (Red, Orange, Yellow, Green,
// Cyan, Blue, Violet, Grey, Black, White, any case); nullopt for anything else, which
// leaves the material as it is.
std::optional<glm::vec3> acmiTint(std::string_view colour);

}  // namespace skylit::scene
