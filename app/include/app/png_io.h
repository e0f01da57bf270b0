// PNG output for frames and bench images, through libpng. RGBA8, row 0 at the top.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace skylit::app {

// Writes w*h pixels (bytes R,G,B,A per pixel) to `path`. Throws std::runtime_error naming
// the path if the file cannot be written.
void writePng(const std::filesystem::path& path, int w, int h, const std::uint32_t* rgba);

// Reads an RGBA8 PNG (any PNG is converted to RGBA8). Throws skylit::InputError naming the
// path if the file is missing or not a PNG.
std::vector<std::uint32_t> readPng(const std::filesystem::path& path, int& w, int& h);

}  // namespace skylit::app
