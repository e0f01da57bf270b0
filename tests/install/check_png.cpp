// check_png FILE WIDTH HEIGHT MIN_COLOURS: exits 0 when FILE is a WIDTHxHEIGHT PNG with at
// least MIN_COLOURS distinct RGBA values, 1 otherwise (saying why). The installed-package
// test uses it to tell a rendered frame from a blank one.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <unordered_set>

#include "app/png_io.h"

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: check_png FILE WIDTH HEIGHT MIN_COLOURS\n");
        return 2;
    }
    try {
        int w = 0, h = 0;
        const auto pixels = skylit::app::readPng(argv[1], w, h);
        if (w != std::atoi(argv[2]) || h != std::atoi(argv[3])) {
            std::fprintf(stderr, "%s: %dx%d, expected %sx%s\n", argv[1], w, h, argv[2], argv[3]);
            return 1;
        }
        const std::unordered_set<std::uint32_t> colours(pixels.begin(), pixels.end());
        const auto minColours = static_cast<std::size_t>(std::atol(argv[4]));
        std::printf("%s: %dx%d, %zu distinct colours (need %zu)\n", argv[1], w, h, colours.size(), minColours);
        return colours.size() >= minColours ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
