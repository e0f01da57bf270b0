// A small scene of three display channels for the tests that drive channels from a CIGI
// host: config/three-channel.toml (channels 1, 0 and 2: left, forward, right) at 96x54 per
// channel, written to a folder with its models' paths made absolute, so that `skylit run`
// and runScene can load it from anywhere. Needs SKYLIT_SOURCE_DIR.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace skylit::testing {

inline std::filesystem::path writeSmallChannelScene(const std::filesystem::path& dir) {
    std::ifstream in(std::filesystem::path(SKYLIT_SOURCE_DIR) / "config" / "three-channel.toml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto replaceAll = [&](const std::string& from, const std::string& to) {
        for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
    };
    std::string models = "\"";
    models += SKYLIT_SOURCE_DIR;
    models += "/models/";
    replaceAll("\"../models/", models);
    replaceAll("width = 1280", "width = 96");
    replaceAll("height = 720", "height = 54");
    const auto path = dir / "channels.toml";
    std::ofstream(path) << text;
    return path;
}

}  // namespace skylit::testing
