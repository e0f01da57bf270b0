// Snapshot to FrameDesc: the double-to-float conversion at render's entry (snapshot.h).
#include "render/snapshot.h"

#include <cmath>
#include <cstdio>
#include <limits>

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

FrameDesc frameFromSnapshot(const scene::Snapshot& s, const SnapshotToFrameOptions& options,
                            FramePrecision* precision) {
    static_assert(scene::kMaxExtraLights + 1 == kMaxLights, "scene's light limit must follow render's");
    static_assert(scene::kMaxOutputPx == kMaxTargetPx, "scene's output limit must follow render's");
    FrameDesc f;
    f.camera.viewFromRender = glm::mat3(glm::transpose(s.camera.enuFromView));
    f.camera.verticalFovRad = static_cast<float>(s.camera.verticalFovRad);
    f.camera.nearM = static_cast<float>(s.camera.nearM);
    f.ambient = static_cast<float>(s.ambient);
    f.clearColour = glm::vec3(s.skyColour);
    for (const auto& l : s.lights) {
        DirectionalLight d;
        d.towardLight = glm::vec3(l.towardLightEnu);
        d.colour = glm::vec3(l.colour);
        d.intensity = static_cast<float>(l.intensity);
        f.lights.push_back(d);
    }
    FramePrecision p;
    auto add = [&](const scene::ObjectState& o, std::uint32_t id, ShadingMode mode) {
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
        f.items.push_back(item);
    };
    f.items.reserve(s.objects.size() + 1);
    for (const auto& o : s.objects)
        if (o.visible && o.mesh) add(o, o.id, options.mode);
    if (s.groundVisible && s.ground.mesh) add(s.ground, kGroundObjectId, options.groundMode);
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
