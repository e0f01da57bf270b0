// Blinn-Phong as docs/bench-scenes.md defines it, the one formula that the `phong` and
// `gouraud` modes, the bench's analytic reference and the tests all evaluate:
//   colour = C*(ka*A + sum kd*max(n.L,0)*Ic) + sum ks*max(n.H,0)^s*Ic,  H = norm(L+V)
// with Ic the light's colour times intensity. Inputs are unit vectors in one frame.
// Where L = -V the half vector is undefined: the specular term is faded linearly to zero
// as |L+V| drops below kHalfVectorFade, so nothing is NaN and the highlight fades smoothly
// (every mode uses the same fade, so they agree there too).
#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "render/types.h"

namespace skylit::render {

inline constexpr float kHalfVectorFade = 1e-3f;

// x^s for x in [0,1] and s > 0. Integer exponents up to 1024 use binary powering, which is
// exact to a few ulps and several times faster than std::pow; others use std::pow.
inline float powLobe(float x, float s) {
    const float r = std::nearbyint(s);
    if (r == s && s >= 1.0f && s <= 1024.0f) {
        unsigned e = static_cast<unsigned>(r);
        float result = 1.0f, base = x;
        while (e) {
            if (e & 1u) result *= base;
            base *= base;
            e >>= 1u;
        }
        return result;
    }
    return std::pow(x, s);
}

// The half vector and its fade weight in [0,1]. Accurate to float rounding; total domain.
struct HalfVector {
    glm::vec3 h;
    float weight;
};
inline HalfVector halfVector(const glm::vec3& towardLight, const glm::vec3& towardEye) {
    const glm::vec3 sum = towardLight + towardEye;
    const float len = glm::length(sum);
    if (!(len > 0.0f)) return {towardEye, 0.0f};
    return {sum / len, len < kHalfVectorFade ? len / kHalfVectorFade : 1.0f};
}

// Blinn-Phong radiance (unclamped linear RGB) at unit normal n seen along unit towardEye.
inline glm::vec3 blinnPhong(const glm::vec3& n, const glm::vec3& towardEye, const DirectionalLight* lights,
                            int lightCount, const scene::Material& m, float ambient) {
    glm::vec3 diffuse(m.ambient * ambient);
    glm::vec3 spec(0.0f);
    for (int i = 0; i < lightCount; ++i) {
        const DirectionalLight& l = lights[i];
        const glm::vec3 ic = l.colour * l.intensity;
        diffuse += m.diffuse * std::max(glm::dot(n, l.towardLight), 0.0f) * ic;
        const HalfVector hv = halfVector(l.towardLight, towardEye);
        spec += m.specular * hv.weight * powLobe(std::max(glm::dot(n, hv.h), 0.0f), m.shininess) * ic;
    }
    return m.colour * diffuse + spec;
}

// Linear [0,1] colour to RGBA8 as docs/bench-scenes.md asks: clamped, rounded to nearest,
// no sRGB encoding, alpha 255.
inline std::uint32_t packRgba8(const glm::vec3& c) {
    auto q = [](float v) {
        v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
        return static_cast<std::uint32_t>(v * 255.0f + 0.5f);
    };
    return q(c.r) | (q(c.g) << 8) | (q(c.b) << 16) | 0xFF000000u;
}

}  // namespace skylit::render
