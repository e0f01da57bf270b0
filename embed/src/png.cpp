// skylit::writePng (include/skylit/skylit.h) through libpng's simplified API; the command
// line's frame writer (app/png_io.h) uses it too.
#include <png.h>

#include <climits>
#include <cstring>
#include <string>

#include "skylit/skylit.h"

namespace skylit {

void writePng(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba,
              std::size_t strideBytes) {
    if (width < 1 || height < 1)
        throw Error("writePng " + path.string() + ": size " + std::to_string(width) + "x" + std::to_string(height) +
                    ": expected at least 1x1");
    const std::size_t rowBytes = 4 * static_cast<std::size_t>(width);
    if (strideBytes < rowBytes || strideBytes > static_cast<std::size_t>(INT_MAX))
        throw Error("writePng " + path.string() + ": strideBytes = " + std::to_string(strideBytes) +
                    ": expected at least 4 * width = " + std::to_string(rowBytes));
    const std::size_t need = (static_cast<std::size_t>(height) - 1) * strideBytes + rowBytes;
    if (rgba.size() < need)
        throw Error("writePng " + path.string() + ": the buffer has " + std::to_string(rgba.size()) +
                    " bytes: expected at least " + std::to_string(need));
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(width);
    image.height = static_cast<png_uint_32>(height);
    image.format = PNG_FORMAT_RGBA;
    // row_stride counts components, one byte each in RGBA8.
    if (!png_image_write_to_file(&image, path.c_str(), 0, rgba.data(), static_cast<png_int_32>(strideBytes), nullptr)) {
        throw Error("cannot write PNG " + path.string() + ": " + image.message);
    }
}

}  // namespace skylit
