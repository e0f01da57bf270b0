// `skylit run` with display channels (app/run.h, docs/channels.md): every channel's frames
// under frames/ch<id>/, a render-time column per channel in frames.csv whose values sum to
// render_total_ms, a channels table in summary.json, --channel drawing one channel (the
// same PNG bytes as in the run of all three), and a --channel the scene lacks refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/run.h"
#include "base/error.h"

namespace {

using namespace skylit::app;

RunOptions threeChannelRun(const std::filesystem::path& out) {
    RunOptions o;
    o.config = std::filesystem::path(SKYLIT_SOURCE_DIR) / "config/three-channel.toml";
    // A tenth of the pixels: each channel 128 x 72 (the frusta stay as they are).
    for (int k = 0; k < 3; ++k) {
        o.overrides.push_back("channels." + std::to_string(k) + ".width=128");
        o.overrides.push_back("channels." + std::to_string(k) + ".height=72");
    }
    o.frames = 5;
    o.every = 4;
    o.threads = 2;
    o.out = out;
    o.keepRecords = true;
    return o;
}

std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(RunChannels, WritesEveryChannelAndItsRenderTime) {
    const auto out = std::filesystem::temp_directory_path() / "skylit-test-run-channels";
    std::filesystem::remove_all(out);
    const RunResult r = runScene(threeChannelRun(out));
    ASSERT_EQ(r.channelIds, (std::vector<int>{1, 0, 2}));
    for (int id : {0, 1, 2}) {
        for (const char* f : {"frame_000000.png", "frame_000004.png"})
            EXPECT_TRUE(std::filesystem::exists(out / "frames" / ("ch" + std::to_string(id)) / f)) << id << " " << f;
    }
    EXPECT_FALSE(std::filesystem::exists(out / "frames" / "frame_000000.png"));

    // frames.csv: the three columns last, summing to render_total_ms (to the 4 decimals written).
    std::istringstream csv(slurp(out / "profile" / "frames.csv"));
    std::string header, line;
    std::getline(csv, header);
    EXPECT_NE(header.find(",ch1_render_ms,ch0_render_ms,ch2_render_ms"), std::string::npos) << header;
    int rows = 0;
    while (std::getline(csv, line)) {
        std::vector<double> v;
        std::istringstream ls(line);
        std::string cell;
        while (std::getline(ls, cell, ',')) v.push_back(cell.find('T') != std::string::npos ? 0.0 : std::stod(cell));
        ASSERT_GE(v.size(), 4u);
        const double sum = v[v.size() - 1] + v[v.size() - 2] + v[v.size() - 3];
        EXPECT_NEAR(sum, v[8], 3e-4) << line;  // render_total_ms, ms
        ++rows;
    }
    EXPECT_EQ(rows, 5);
    const auto j = nlohmann::json::parse(slurp(out / "profile" / "summary.json"));
    ASSERT_EQ(j["channels"].size(), 3u);
    EXPECT_EQ(j["channels"][1]["id"], 0);
    EXPECT_EQ(j["channels"][1]["width"], 128);
    EXPECT_GT(j["channels"][1]["render_ms"]["p50"].get<double>(), 0.0);

    // --channel 2 alone: the same bytes as channel 2 of the run of all three.
    const auto outOne = std::filesystem::temp_directory_path() / "skylit-test-run-channel-2";
    std::filesystem::remove_all(outOne);
    RunOptions one = threeChannelRun(outOne);
    one.channel = 2;
    one.threads = 1;
    const RunResult r2 = runScene(one);
    EXPECT_EQ(r2.channelIds, std::vector<int>{2});
    EXPECT_EQ(r2.channelsInScene, 3u);
    const std::string a = slurp(out / "frames" / "ch2" / "frame_000004.png");
    const std::string b = slurp(outOne / "frames" / "ch2" / "frame_000004.png");
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == b);
    EXPECT_FALSE(std::filesystem::exists(outOne / "frames" / "ch0"));
    std::filesystem::remove_all(out);
    std::filesystem::remove_all(outOne);
}

TEST(RunChannels, AChannelTheSceneLacksIsRefused) {
    RunOptions o = threeChannelRun(std::filesystem::temp_directory_path() / "skylit-test-run-channel-bad");
    o.channel = 7;
    try {
        runScene(o);
        FAIL() << "no error";
    } catch (const skylit::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected one of 1, 0, 2"), std::string::npos) << e.what();
    }
    o.channel.reset();
    o.governor = true;
    EXPECT_THROW(runScene(o), skylit::InputError);
}

}  // namespace
