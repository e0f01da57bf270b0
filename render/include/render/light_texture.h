// The shared light textures of the method (docs/method.md): images of a unit sphere
// seen along +Z and lit from the viewer, so that the texel at disc point (x, y) holds the
// shading of the normal (x, y, z), z = sqrt(1 - x^2 - y^2). Each texture has two channels,
// computed analytically and sampled nearest:
//   diffuse  = z       (n.H; the faithful mode's diffuse, per the paper)
//   specular = z^s     ((n.H)^s, the Blinn-Phong lobe of shininess s)
// and zero outside the disc. A texture depends on the lobe s alone, so a bank keyed by s
// holds one per lobe, shared by every object with that shininess.
//
// The image is radially symmetric, so it comes in three layouts holding the same function:
//   Full      M x M texels, indexed by the paper's p = M/2 (1 + x), q = M/2 (1 + y);
//   Quadrant  (M/2) x (M/2), indexed by |p - M/2|, |q - M/2| (a quarter of the memory);
//   Radial    a 1-D table of kRadialPerSide * M entries in r^2 = x^2 + y^2.
// and in two formats, 8-bit (as the paper) or float. The bench measures each one's speed
// and error; the default is the one that wins (see bench/RESULTS.md).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

namespace skylit::render {

enum class TextureLayout : std::uint8_t { Full, Quadrant, Radial };
enum class TextureFormat : std::uint8_t { U8, F32 };
std::string_view toString(TextureLayout l);
std::string_view toString(TextureFormat f);
bool parseTextureLayout(std::string_view s, TextureLayout& out);
bool parseTextureFormat(std::string_view s, TextureFormat& out);

inline constexpr int kRadialPerSide = 4;  // radial entries per texel of side M

struct LightTextureDesc {
    int size = 256;  // M >= 2 (the side of the full image)
    TextureLayout layout = TextureLayout::Radial;
    TextureFormat format = TextureFormat::F32;
};

class LightTexture {
public:
    // Builds the texture for lobe `shininess` (> 0). Throws InputError (base/error.h) if
    // size < 2 or shininess is not > 0.
    LightTexture(float shininess, const LightTextureDesc& desc);

    float shininess() const { return shininess_; }
    const LightTextureDesc& desc() const { return desc_; }
    int side() const { return side_; }        // texels per row of the stored table
    int entries() const { return entries_; }  // texels stored per channel
    std::size_t bytes() const;

    // Channel tables (one of the two formats is filled), row-major, `entries()` long.
    const float* diffuseF32() const { return diffF_.data(); }
    const float* specularF32() const { return specF_.data(); }
    const std::uint8_t* diffuseU8() const { return diffU8_.data(); }
    const std::uint8_t* specularU8() const { return specU8_.data(); }

    // Nearest-texel lookup at disc point (x, y) in [-1, 1]^2, value in [0, 1]. The slow,
    // obvious form of what the rasterizer inlines; the tests compare the two.
    float sampleDiffuse(float x, float y) const;
    float sampleSpecular(float x, float y) const;
    // The index into the channel tables for disc point (x, y), per the layout.
    int indexOf(float x, float y) const;

private:
    float shininess_;
    LightTextureDesc desc_;
    int side_ = 0, entries_ = 0;
    std::vector<float> diffF_, specF_;
    std::vector<std::uint8_t> diffU8_, specU8_;
};

// One texture per lobe, created on first use and shared; thread-safe.
class LightTextureBank {
public:
    explicit LightTextureBank(LightTextureDesc desc = {}) : desc_(desc) {}
    const LightTexture& get(float shininess);
    std::size_t size() const;
    const LightTextureDesc& desc() const { return desc_; }

private:
    LightTextureDesc desc_;
    mutable std::mutex mutex_;
    std::map<float, std::unique_ptr<LightTexture>> textures_;
};

}  // namespace skylit::render
