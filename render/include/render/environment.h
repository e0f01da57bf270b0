// What a frame shows behind and around its objects: the sky (render/sky.h), the sun's disc,
// a textured ground that reaches the horizon, and the aerial perspective (haze) that fades
// the ground toward the horizon's colour with distance. All of it is drawn per pixel by the
// background pass (render/src/background.h) before the objects, which depth-test against
// the ground. With `enabled` false a frame clears to FrameDesc::clearColour as before, so
// the shading benchmarks and their errors do not change.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace skylit::render {

struct Environment {
    bool enabled = false;
    // Render frame (camera-relative, the scene origin's ENU axes): the local vertical at the
    // eye, and the unit vector toward the sun (below the horizon at night).
    glm::vec3 up{0.0f, 0.0f, 1.0f};
    glm::vec3 towardSun{0.0f, 0.0f, 1.0f};
    float turbidity = 3.0f;  // Preetham's T, [1.7, 10]
    // The sun's disc, 0.53° across, in this display colour (drawn where the sun is above the
    // ground's horizon).
    glm::vec3 sunDiscColour{1.0f, 0.97f, 0.9f};
    bool drawSunDisc = true;
    // Meteorological visibility in metres: the distance at which contrast falls to 2 %, so
    // the extinction coefficient is 3.912 / visibilityM per metre (Koschmieder). 0: no haze.
    float visibilityM = 0.0f;
    // The ground: a sphere of groundRadiusM about the Earth's centre, which lies straight
    // down from the eye at eyeHeightM above it, so the horizon dips as it does from altitude.
    bool drawGround = true;
    float eyeHeightM = 100.0f;         // above the ground sphere; clamped to >= 0.01 m
    float groundRadiusM = 6371000.0f;  // the ellipsoid's local mean radius plus the ground's height
    glm::vec3 groundLitColour{0.3f};   // the ground's material colour times its lighting (display)
    // The eye's position on the ground texture's plane (render X and Y, metres), reduced
    // modulo the texture's period (kGroundTexturePeriodM) in double by the caller, so that
    // float texture coordinates keep centimetre precision anywhere on Earth.
    glm::vec2 eyeTextureM{0.0f};
};

// The ground texture's period in metres: the caller reduces eyeTextureM modulo this.
inline constexpr double kGroundTexturePeriodM = 8192.0;
// The sun's angular radius, radians (0.53° across: the mean apparent diameter).
inline constexpr float kSunAngularRadiusRad = 0.004625f;

}  // namespace skylit::render
