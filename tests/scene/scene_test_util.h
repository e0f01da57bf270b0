// Shared by the scene-file tests: a minimal valid scene, the error a text gives, and the
// error that building a World of a parsed scene gives.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/error.h"
#include "scene/scene_file.h"
#include "scene/world.h"

namespace skylit::scene::testing {

inline const std::string kMinimal = R"([origin]
lat_deg = 10.0
lon_deg = 20.0

[[objects]]
model = "m.obj"
motion = { type = "static", lat_deg = 10.0, lon_deg = 20.0 }
)";

// Parses `text` as "scene.toml" (base folder "/base") and returns the error; fails the
// test, quoting the text's start (texts here can be megabytes), if none is thrown.
inline InputError errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        parseSceneText(text, "scene.toml", "/base", overrides);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text.substr(0, 400);
    return InputError("none");
}

// Builds a World of `c` and returns its error; fails the test if none is thrown (a model
// file that cannot be read is found only then).
inline InputError worldErrorOf(const SceneConfig& c) {
    try {
        World w(c);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error building the World";
    return InputError("none");
}

// A scene text and a phrase its error must hold.
struct ErrorCase {
    std::string text, expect;
};

// Each text (kMinimal and entries after it) fails as scene.toml, on a line past kMinimal's
// seven, with its phrase in the message.
inline void expectErrorsAfterMinimal(const std::vector<ErrorCase>& cases) {
    for (const ErrorCase& c : cases) {
        const InputError e = errorOf(c.text);
        EXPECT_EQ(e.file(), "scene.toml") << c.expect;
        EXPECT_GT(e.line(), 7) << e.what();
        EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
}

}  // namespace skylit::scene::testing
