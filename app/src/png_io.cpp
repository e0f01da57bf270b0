// PNG encode and decode with libpng's simplified API.
#include "app/png_io.h"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "base/error.h"
#include "skylit/skylit.h"

namespace skylit::app {

void writePng(const std::filesystem::path& path, int w, int h, const std::uint32_t* rgba) {
    // Through a temporary name renamed into place, so that a reader (or a run stopped by a
    // full disk) never leaves half an image under the final name. One encoder for the
    // library and the command line (embed/src/png.cpp).
    const std::filesystem::path tmp = path.string() + ".tmp";
    const std::size_t bytes = 4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    try {
        skylit::writePng(tmp, w, h, {reinterpret_cast<const std::uint8_t*>(rgba), bytes},
                         4 * static_cast<std::size_t>(w));
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

std::vector<std::uint32_t> readPng(const std::filesystem::path& path, int& w, int& h) {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) {
        throw InputError(path.string(), 0, 0, std::string("expected a PNG file: ") + image.message);
    }
    image.format = PNG_FORMAT_RGBA;
    std::vector<std::uint32_t> pixels(static_cast<std::size_t>(image.width) * image.height);
    if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
        throw InputError(path.string(), 0, 0, std::string("corrupt PNG: ") + image.message);
    }
    w = static_cast<int>(image.width);
    h = static_cast<int>(image.height);
    return pixels;
}

}  // namespace skylit::app
