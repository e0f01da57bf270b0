// The `skylit` command line end to end, as a user meets it: bad input gives exit 2 and a
// message naming the file (and line) or the option and what was expected; `skylit
// profile` exits 3 when the p99 exceeds the budget; --video without ffmpeg stops before the
// first frame; --help explains. Runs the built binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "shell.h"

namespace {

using Outcome = skylit::testing::ShellResult;

Outcome run(const std::string& args) {
    return skylit::testing::shell(std::string(SKYLIT_BIN) + " " + args);
}

const std::string kSmall = "--embedded --set output.width=32 --set output.height=18 --frames 3 ";

TEST(Cli, MissingSceneFileIsExit2NamingIt) {
    const Outcome o = run("run /nonexistent/scene.toml");
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("/nonexistent/scene.toml"), std::string::npos) << o.output;
}

TEST(Cli, BadSceneKeyIsExit2NamingFileAndLine) {
    const auto path = std::filesystem::temp_directory_path() / "skylit-cli-bad.toml";
    {
        std::ofstream f(path);
        f << "[origin]\nlat_deg = 47.0\nlon_deg = 8.0\n\n[output]\nwidht = 3\n";
    }
    const Outcome o = run("run " + path.string() + " --out " + (path.parent_path() / "skylit-cli-out").string());
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find(path.string() + ":6"), std::string::npos) << o.output;
    std::filesystem::remove(path);
}

TEST(Cli, UnwritableOutputIsExit2BeforeAnyWork) {
    const Outcome o = run("run " + kSmall + "--out /proc/skylit-cli-cannot");
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("/proc/skylit-cli-cannot"), std::string::npos) << o.output;
    EXPECT_EQ(o.output.find("frames |"), std::string::npos) << "a summary means frames were rendered";
}

TEST(Cli, VideoWithoutFfmpegIsExit2AtStartUp) {
    // PATH without ffmpeg (an empty folder); the binary is named by its full path.
    const auto dir = std::filesystem::temp_directory_path() / "skylit-cli-no-ffmpeg";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "bin");
    const Outcome o = skylit::testing::shell("env PATH=" + (dir / "bin").string() + " " + std::string(SKYLIT_BIN) +
                                             " run " + kSmall + "--video --out " + (dir / "out").string());
    EXPECT_EQ(o.exitCode, 2) << o.output;
    EXPECT_NE(o.output.find("skylit: error: --video needs ffmpeg on PATH"), std::string::npos) << o.output;
    EXPECT_EQ(o.output.find("frames |"), std::string::npos) << "a summary means frames were rendered";
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frames"));
    std::filesystem::remove_all(dir);
}

TEST(Cli, BadOptionValuesAreExit2NamingTheOptionAndWhatIsAllowed) {
    // Each case: the arguments, what the message must name, and a word of what is allowed.
    const char* cases[][3] = {{"run --embedded --frames 0", "--frames", "expected"},
                              {"run --embedded --frames 5:2", "--frames", "expected"},
                              {"run --embedded --threads -1", "--threads", "range"},
                              {"run --embedded --every -2", "--every", "range"},
                              {"run --embedded --set output.widht=3", "output.widht", "did you mean 'width'"}};
    for (const auto& c : cases) {
        const Outcome o = run(c[0]);
        EXPECT_EQ(o.exitCode, 2) << c[0] << "\n" << o.output;
        EXPECT_NE(o.output.find(c[1]), std::string::npos) << c[0] << "\n" << o.output;
        EXPECT_NE(o.output.find(c[2]), std::string::npos) << c[0] << "\n" << o.output;
    }
}

TEST(Cli, ProfileExitsThreeOverBudgetAndZeroUnder) {
    const auto out = std::filesystem::temp_directory_path() / "skylit-cli-profile";
    const Outcome over = run("profile " + kSmall + "--set budget.frame_ms=0.000001 --out " + out.string());
    EXPECT_EQ(over.exitCode, 3) << over.output;
    const Outcome under = run("profile " + kSmall + "--set budget.frame_ms=10000 --out " + out.string());
    EXPECT_EQ(under.exitCode, 0) << under.output;
    EXPECT_TRUE(std::filesystem::exists(out / "profile" / "summary.json"));
    std::filesystem::remove_all(out);
}

TEST(Cli, HelpExplainsTheRunOptions) {
    const Outcome o = run("run --help");
    EXPECT_EQ(o.exitCode, 0) << o.output;
    for (const char* opt : {"--frames", "--threads", "--governor", "--realtime", "--video", "--out"}) {
        EXPECT_NE(o.output.find(opt), std::string::npos) << opt;
    }
}

}  // namespace
