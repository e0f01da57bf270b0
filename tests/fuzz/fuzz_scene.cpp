// libFuzzer entry point for scene files with --set overrides. The input is split: each
// leading line that starts with "--set " is one override (the rest of the line, as the
// command line would pass it), and everything after the first other line is the TOML text.
// parseSceneText reads nothing but the text, so no file is touched. An InputError is the
// expected outcome for bad input; anything else (a crash, a stack overflow, a sanitizer
// report, another exception, a SKYLIT_CHECK) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view rest(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> overrides;
    constexpr std::string_view kSet = "--set ";
    while (rest.substr(0, kSet.size()) == kSet) {
        const std::size_t eol = rest.find('\n');
        const std::string_view line = rest.substr(kSet.size(), eol == std::string_view::npos ? std::string_view::npos
                                                                                             : eol - kSet.size());
        overrides.emplace_back(line);
        rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
    }
    try {
        (void)skylit::scene::parseSceneText(rest, "fuzz.toml", "/nonexistent", overrides);
    } catch (const skylit::InputError&) {
    }
    return 0;
}
