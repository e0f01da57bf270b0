// Snapshot to FrameDesc: the double-to-float conversion at render's entry (snapshot.h).
#include "render/snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "render/limits.h"

namespace skylit::render {

glm::mat4 renderFromObject(const scene::SceneFrame& frame, const glm::dvec3& eyeEcefM, const scene::BodyPose& pose,
                           double scale) {
    // The subtraction is the step that must stay in double: both operands are ~6.4e6 m.
    const glm::dvec3 offsetRender = frame.enuFromEcef * (pose.ecefM - eyeEcefM);
    const glm::dmat3 linear = glm::mat3_cast(pose.enuFromBody) * scale;
    glm::dmat4 m(linear);
    m[3] = glm::dvec4(offsetRender, 1.0);
    return glm::mat4(m);
}

Camera cameraFromPose(const scene::CameraPose& pose) {
    Camera c;
    c.viewFromRender = glm::mat3(glm::transpose(pose.enuFromView));
    c.verticalFovRad = static_cast<float>(pose.verticalFovRad);
    c.nearM = static_cast<float>(pose.nearM);
    return c;
}

Camera channelCamera(const scene::CameraPose& camera, const scene::ChannelConfig& channel) {
    Camera c = cameraFromPose(scene::channelPose(camera, channel));
    if (channel.frustumGiven) {
        constexpr double kRadPerDeg = 0.017453292519943295;
        const double l = std::tan(channel.leftDeg * kRadPerDeg), r = std::tan(channel.rightDeg * kRadPerDeg);
        const double b = std::tan(channel.bottomDeg * kRadPerDeg), t = std::tan(channel.topDeg * kRadPerDeg);
        c.offAxis = true;
        c.tanLeft = static_cast<float>(l);
        c.tanRight = static_cast<float>(r);
        c.tanBottom = static_cast<float>(b);
        c.tanTop = static_cast<float>(t);
        c.verticalFovRad = static_cast<float>((channel.bottomDeg + channel.topDeg) * kRadPerDeg);
    }
    return c;
}

FrameDesc frameFromSnapshot(const scene::Snapshot& s, const SnapshotToFrameOptions& options, FramePrecision* precision,
                            const scene::World::ParallelFor& parallel) {
    static_assert(scene::kMaxExtraLights + 1 == kMaxLights, "scene's light limit must follow render's");
    static_assert(scene::kMaxOutputPx == kMaxTargetPx, "scene's output limit must follow render's");
    static_assert(scene::kGroundTexturePeriodM == kGroundTexturePeriodM, "the ground texture's period, said twice");
    FrameDesc f;
    f.camera = cameraFromPose(s.camera);
    f.ambient = static_cast<float>(s.ambient);
    f.clearColour = glm::vec3(s.skyColour);
    for (const auto& l : s.lights) {
        DirectionalLight d;
        d.towardLight = glm::vec3(l.towardLightEnu);
        d.colour = glm::vec3(l.colour);
        d.intensity = static_cast<float>(l.intensity);
        f.lights.push_back(d);
    }
    auto makeItem = [&](const scene::ObjectState& o, std::uint32_t id, ShadingMode mode, FramePrecision& p) {
        DrawItem item;
        item.mesh = o.mesh;
        item.renderFromObject = renderFromObject(s.frame, s.camera.ecefM, o.pose, o.scale);
        item.material = o.material;
        item.mode = mode;
        item.id = id;
        for (int i = 0; i < 3; ++i) {
            const float m = std::fabs(item.renderFromObject[3][i]);
            if (m > p.maxMagnitudeM) p.maxMagnitudeM = m, p.itemId = id;
        }
        return item;
    };
    auto drawn = [](const scene::ObjectState& o) { return o.visible && o.mesh; };

    // The objects in fixed chunks: each chunk counts its drawn objects, the counts give
    // each chunk its first item, then each chunk fills its items and its largest
    // magnitude. The chunks' maxima are taken in order with the same strict comparison,
    // so the first item of the largest magnitude wins, as in one pass; nothing depends on
    // the thread count.
    constexpr std::size_t kChunk = 1024;
    const std::size_t n = s.objects.size();
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    auto run = [&](const std::function<void(int)>& fn) {
        if (parallel && chunks > 1) parallel(static_cast<int>(chunks), fn);
        else
            for (std::size_t c = 0; c < chunks; ++c) fn(static_cast<int>(c));
    };
    std::vector<std::size_t> first(chunks + 1, 0);
    run([&](int c) {
        const std::size_t begin = static_cast<std::size_t>(c) * kChunk, end = std::min(n, begin + kChunk);
        std::size_t k = 0;
        for (std::size_t i = begin; i < end; ++i) k += drawn(s.objects[i]) ? 1 : 0;
        first[static_cast<std::size_t>(c) + 1] = k;
    });
    for (std::size_t c = 0; c < chunks; ++c) first[c + 1] += first[c];
    // With the environment on, the ground is the background pass's sphere, not the square mesh.
    const bool ground = !s.environment.enabled && s.groundVisible && s.ground.mesh;
    f.items.resize(first[chunks] + (ground ? 1 : 0));
    std::vector<FramePrecision> chunkPrecision(chunks);
    run([&](int c) {
        const std::size_t begin = static_cast<std::size_t>(c) * kChunk, end = std::min(n, begin + kChunk);
        std::size_t k = first[static_cast<std::size_t>(c)];
        FramePrecision& p = chunkPrecision[static_cast<std::size_t>(c)];
        for (std::size_t i = begin; i < end; ++i) {
            const scene::ObjectState& o = s.objects[i];
            if (drawn(o)) f.items[k++] = makeItem(o, o.id, options.mode, p);
        }
    });
    FramePrecision p;
    for (const FramePrecision& cp : chunkPrecision) {
        if (cp.maxMagnitudeM > p.maxMagnitudeM) p.maxMagnitudeM = cp.maxMagnitudeM, p.itemId = cp.itemId;
    }
    if (ground) f.items.back() = makeItem(s.ground, kGroundObjectId, options.groundMode, p);
    if (s.environment.enabled) {
        const scene::EnvironmentState& e = s.environment;
        Environment& env = f.environment;
        env.enabled = true;
        env.up = glm::vec3(e.upEnu);
        env.towardSun = glm::vec3(s.sun.enu);
        env.turbidity = static_cast<float>(e.turbidity);
        env.visibilityM = static_cast<float>(e.visibilityM);
        env.drawGround = s.groundVisible;
        env.eyeHeightM = static_cast<float>(e.eyeHeightM);
        env.groundRadiusM = static_cast<float>(e.groundRadiusM);
        env.eyeTextureM = glm::vec2(e.eyeTextureM);
        // The ground's colour lit as a level surface: ambient plus each light's diffuse.
        const scene::Material& m = s.ground.material;
        glm::vec3 light(m.ambient * f.ambient);
        for (const DirectionalLight& l : f.lights)
            light += m.diffuse * std::max(glm::dot(env.up, l.towardLight), 0.0f) * l.colour * l.intensity;
        env.groundLitColour = m.colour * light;
        // The disc takes the sun light's colour (reddened by the scene toward the horizon),
        // brightened so that its brightest channel is 1.
        const glm::vec3 sunColour = s.lights.empty() ? glm::vec3(1.0f) : glm::vec3(s.lights.front().colour);
        env.sunDiscColour = sunColour / std::max({sunColour.r, sunColour.g, sunColour.b, 1e-6f});
        env.drawSunDisc = s.sun.elevationDeg > -1.0;
    }
    p.spacingM = std::nextafter(p.maxMagnitudeM, std::numeric_limits<float>::infinity()) - p.maxMagnitudeM;
    if (precision) *precision = p;
    return f;
}

std::string describe(const FramePrecision& p) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "largest float to render: %.1f m (spacing %.2g m, item %u)",
                  static_cast<double>(p.maxMagnitudeM), static_cast<double>(p.spacingM), p.itemId);
    return buf;
}

}  // namespace skylit::render
