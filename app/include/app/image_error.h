// Image error between a reference and a test image over a pixel mask, in 0-255 units:
// PSNR in dB (peak 255, mean squared error over the R, G, B channels of masked pixels),
// largest and mean absolute channel difference. Used by the shading bench and the tests.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace skylit::app {

struct ImageError {
    std::uint64_t pixels = 0;                                 // masked pixels compared
    double psnrDb = std::numeric_limits<double>::infinity();  // inf when identical
    int maxAbs = 0;
    double meanAbs = 0.0;
};

// `mask` selects pixels (nonzero = compared); empty compares every pixel. Both images are
// RGBA8 as packed by render (bytes R, G, B, A); alpha is ignored. Throws InputError
// (base/error.h) unless the images, and a mask that is not empty, have one size.
ImageError compareImages(const std::vector<std::uint32_t>& reference, const std::vector<std::uint32_t>& test,
                         const std::vector<std::uint8_t>& mask);

}  // namespace skylit::app
