// Analytic generation and reference sampling of the light textures, and the bank.
#include "render/light_texture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "base/error.h"

namespace skylit::render {

std::string_view toString(TextureLayout l) {
    switch (l) {
        case TextureLayout::Full: return "full";
        case TextureLayout::Quadrant: return "quadrant";
        case TextureLayout::Radial: return "radial";
    }
    return "?";
}
std::string_view toString(TextureFormat f) {
    return f == TextureFormat::U8 ? "u8" : "f32";
}
bool parseTextureLayout(std::string_view s, TextureLayout& out) {
    for (auto l : {TextureLayout::Full, TextureLayout::Quadrant, TextureLayout::Radial}) {
        if (s == toString(l)) {
            out = l;
            return true;
        }
    }
    return false;
}
bool parseTextureFormat(std::string_view s, TextureFormat& out) {
    if (s == "u8") {
        out = TextureFormat::U8;
        return true;
    }
    if (s == "f32") {
        out = TextureFormat::F32;
        return true;
    }
    return false;
}

LightTexture::LightTexture(float shininess, const LightTextureDesc& desc) : shininess_(shininess), desc_(desc) {
    if (desc.size < 2) throw InputError("light texture size " + std::to_string(desc.size) + ": expected >= 2");
    if (!(shininess > 0.0f)) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", static_cast<double>(shininess));
        throw InputError(std::string("light texture shininess ").append(value).append(": expected > 0"));
    }
    const int m = desc.size;
    // Every entry is evaluated at its texel centre in double, then rounded once.
    std::vector<double> r2;
    switch (desc.layout) {
        case TextureLayout::Full:
            side_ = m;
            for (int j = 0; j < m; ++j)
                for (int i = 0; i < m; ++i) {
                    const double x = (i + 0.5) * 2.0 / m - 1.0, y = (j + 0.5) * 2.0 / m - 1.0;
                    r2.push_back(x * x + y * y);
                }
            break;
        case TextureLayout::Quadrant:
            // Texel (i, j) of the quadrant is texel (m/2 + i, m/2 + j) of the full image;
            // an odd m keeps its centre row and column at index 0.
            side_ = (m + 1) / 2;
            for (int j = 0; j < side_; ++j)
                for (int i = 0; i < side_; ++i) {
                    const double x = (m % 2 ? i : i + 0.5) * 2.0 / m;
                    const double y = (m % 2 ? j : j + 0.5) * 2.0 / m;
                    r2.push_back(x * x + y * y);
                }
            break;
        case TextureLayout::Radial:
            side_ = kRadialPerSide * m;
            for (int k = 0; k < side_; ++k) r2.push_back((k + 0.5) / side_);
            break;
    }
    entries_ = static_cast<int>(r2.size());
    std::vector<double> d(r2.size()), s(r2.size());
    for (std::size_t k = 0; k < r2.size(); ++k) {
        if (r2[k] < 1.0) {
            const double z = std::sqrt(1.0 - r2[k]);
            d[k] = z;
            s[k] = std::pow(z, static_cast<double>(shininess));
        }
    }
    if (desc.format == TextureFormat::F32) {
        diffF_.assign(d.begin(), d.end());
        specF_.assign(s.begin(), s.end());
        // Pad one entry so the rasterizer's clamp-free index (which can reach entries_
        // exactly on the rim) reads a dark texel.
        diffF_.push_back(0.0f);
        specF_.push_back(0.0f);
    } else {
        auto q = [](double v) { return static_cast<std::uint8_t>(std::lround(v * 255.0)); };
        for (std::size_t k = 0; k < r2.size(); ++k) {
            diffU8_.push_back(q(d[k]));
            specU8_.push_back(q(s[k]));
        }
        diffU8_.push_back(0);
        specU8_.push_back(0);
    }
}

std::size_t LightTexture::bytes() const {
    return diffF_.size() * sizeof(float) + specF_.size() * sizeof(float) + diffU8_.size() + specU8_.size();
}

int LightTexture::indexOf(float x, float y) const {
    const int m = desc_.size;
    switch (desc_.layout) {
        case TextureLayout::Full: {
            const float h = static_cast<float>(m) * 0.5f;
            const int i = std::clamp(static_cast<int>(h * (1.0f + x)), 0, m - 1);
            const int j = std::clamp(static_cast<int>(h * (1.0f + y)), 0, m - 1);
            return j * m + i;
        }
        case TextureLayout::Quadrant: {
            const float h = static_cast<float>(m) * 0.5f;
            const float o = m % 2 ? 0.5f : 0.0f;
            const int i = std::clamp(static_cast<int>(std::fabs(h * x) + o), 0, side_ - 1);
            const int j = std::clamp(static_cast<int>(std::fabs(h * y) + o), 0, side_ - 1);
            return j * side_ + i;
        }
        case TextureLayout::Radial: {
            const float r2 = x * x + y * y;
            return std::clamp(static_cast<int>(r2 * static_cast<float>(side_)), 0, side_);
        }
    }
    return 0;
}

float LightTexture::sampleDiffuse(float x, float y) const {
    const int k = indexOf(x, y);
    return desc_.format == TextureFormat::F32 ? diffF_[k] : diffU8_[k] / 255.0f;
}
float LightTexture::sampleSpecular(float x, float y) const {
    const int k = indexOf(x, y);
    return desc_.format == TextureFormat::F32 ? specF_[k] : specU8_[k] / 255.0f;
}

const LightTexture& LightTextureBank::get(float shininess) {
    std::lock_guard lock(mutex_);
    auto& slot = textures_[shininess];
    if (!slot) slot = std::make_unique<LightTexture>(shininess, desc_);
    return *slot;
}

std::size_t LightTextureBank::size() const {
    std::lock_guard lock(mutex_);
    return textures_.size();
}

}  // namespace skylit::render
