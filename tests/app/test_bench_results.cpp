// The error table of bench/RESULTS.md ("## Shading", "Error") as published: `skylit bench
// shading` on the one-sphere scenes at 640x480 (affine interpolation, M = 256, radial, f32:
// the bench's defaults) must reproduce each published PSNR within 0.15 dB (the table rounds
// to 0.1 dB, so 0.05 dB of that is rounding) and each max error within 1 level of 255.
// Errors do not depend on the machine or the thread count, only on the arithmetic, so a
// change that moves them is a change to the published results, which must be updated with
// it. Runs the built binary (about a second).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "shell.h"

namespace {

namespace fs = std::filesystem;

constexpr double kPsnrMarginDb = 0.15;
constexpr int kMaxErrMarginLevels = 1;

struct Published {
    const char* mode;
    int triangles;
    double psnrDb;
    int maxErr;
    double highlightPsnrDb;
    double analyticPsnrDb;
};

// bench/RESULTS.md, "### Error", the 640x480 rows of the one-sphere scenes.
constexpr Published kPublished[] = {
    {"gouraud", 16, 18.2, 74, 17.6, 16.9},     {"lighttex-split", 16, 23.7, 55, 28.0, 16.0},
    {"gouraud", 160, 26.3, 79, 20.5, 25.0},    {"lighttex-split", 160, 37.5, 18, 42.8, 31.0},
    {"flat", 1600, 30.9, 64, 25.5, 30.8},      {"gouraud", 1600, 39.8, 28, 33.6, 39.5},
    {"lighttex", 1600, 20.4, 151, 15.8, 20.5}, {"lighttex-split", 1600, 51.6, 8, 54.7, 48.0},
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
    return out;
}

TEST(BenchResults, ShadingErrorTableIsReproducedAsPublished) {
    const fs::path out = fs::temp_directory_path() / ("skylit-bench-results-" + std::to_string(::getpid()));
    fs::remove_all(out);
    const skylit::testing::ShellResult r = skylit::testing::shell(
        std::string(SKYLIT_BIN) +
        " bench shading --sphere 16 --sphere 160 --sphere 1600 --size 640x480 --mode flat --mode "
        "gouraud"
        " --mode phong --mode lighttex --mode lighttex-split --frames 1 --warmup 0 --threads 1"
        " --no-texture-study --out " +
        out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(out / "shading.csv");
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    const std::vector<std::string> header = split(line);
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
    for (const char* c : {"mode", "triangles", "objects", "interp", "texture_size", "psnr_db", "max_abs_err",
                          "psnr_highlight_db", "psnr_analytic_db"})
        ASSERT_TRUE(col.count(c)) << "shading.csv has no column " << c << ": " << line;
    int matched = 0;
    while (std::getline(in, line)) {
        const std::vector<std::string> f = split(line);
        ASSERT_EQ(f.size(), header.size()) << line;
        if (f[col["objects"]] != "1") continue;
        for (const Published& p : kPublished) {
            if (f[col["mode"]] != p.mode || std::stoi(f[col["triangles"]]) != p.triangles) continue;
            ++matched;
            const std::string what = std::string(p.mode) + " at " + std::to_string(p.triangles) + " triangles";
            EXPECT_EQ(f[col["interp"]], "affine") << what;
            EXPECT_EQ(f[col["texture_size"]], "256") << what;
            EXPECT_NEAR(std::stod(f[col["psnr_db"]]), p.psnrDb, kPsnrMarginDb) << what << ": PSNR, dB";
            EXPECT_NEAR(std::stoi(f[col["max_abs_err"]]), p.maxErr, kMaxErrMarginLevels)
                << what << ": max error, levels";
            EXPECT_NEAR(std::stod(f[col["psnr_highlight_db"]]), p.highlightPsnrDb, kPsnrMarginDb)
                << what << ": highlight PSNR, dB";
            EXPECT_NEAR(std::stod(f[col["psnr_analytic_db"]]), p.analyticPsnrDb, kPsnrMarginDb)
                << what << ": analytic-sphere PSNR, dB";
        }
    }
    EXPECT_EQ(matched, static_cast<int>(std::size(kPublished))) << "rows of the published table found";
    fs::remove_all(out);
}

}  // namespace
