// PSNR and absolute errors between RGBA8 images over a mask.
#include "app/image_error.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "base/error.h"

namespace skylit::app {

ImageError compareImages(const std::vector<std::uint32_t>& reference, const std::vector<std::uint32_t>& test,
                         const std::vector<std::uint8_t>& mask) {
    if (reference.size() != test.size() || (!mask.empty() && mask.size() != reference.size())) {
        throw InputError("compareImages: " + std::to_string(reference.size()) + " reference, " +
                         std::to_string(test.size()) + " test and " + std::to_string(mask.size()) +
                         " mask pixels; expected images of one size and an empty mask or one of theirs");
    }
    ImageError e;
    double sumSq = 0.0, sumAbs = 0.0;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        if (!mask.empty() && !mask[i]) continue;
        ++e.pixels;
        for (int c = 0; c < 3; ++c) {
            const int a = static_cast<int>((reference[i] >> (8 * c)) & 0xFFu);
            const int b = static_cast<int>((test[i] >> (8 * c)) & 0xFFu);
            const int d = std::abs(a - b);
            sumSq += static_cast<double>(d) * d;
            sumAbs += d;
            if (d > e.maxAbs) e.maxAbs = d;
        }
    }
    if (e.pixels == 0) {
        e.psnrDb = std::numeric_limits<double>::quiet_NaN();
        return e;
    }
    const double n = 3.0 * static_cast<double>(e.pixels);
    e.meanAbs = sumAbs / n;
    const double mse = sumSq / n;
    e.psnrDb = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    return e;
}

}  // namespace skylit::app
