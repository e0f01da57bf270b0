// The per-object step of the light-texture method (render/object_lighting.h), shared by the
// renderer's object stage and app's GL backend. Its float operations are those the renderer
// has always made, in the same order: `skylit run` frames are the reference images, and they
// must not move by a bit when this code moves.
#include "render/object_lighting.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "base/error.h"
#include "render/bisector.h"
#include "render/shading.h"

namespace skylit::render {

BoundingSphere boundingSphere(const scene::TriangleMesh& m) {
    if (m.positions.empty()) return {glm::vec3(0.0f), 0.0f};
    glm::vec3 lo = m.positions[0], hi = lo;
    for (const auto& p : m.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 c = 0.5f * (lo + hi);
    float r2 = 0.0f;
    for (const auto& p : m.positions) r2 = std::max(r2, glm::dot(p - c, p - c));
    return {c, std::sqrt(r2)};
}

ObjectLighting objectLighting(const FrameDesc& frame, const DrawItem& item, const glm::vec3& centreObject) {
    if (frame.lights.size() > static_cast<std::size_t>(kMaxLights)) {
        throw InputError("the frame has " + std::to_string(frame.lights.size()) + " lights: expected at most " +
                         std::to_string(kMaxLights));
    }
    const scene::Material& m = item.material;
    ObjectLighting o;
    o.normalRenderFromObject = normalMatrix(item.renderFromObject);
    o.centreRender = glm::vec3(item.renderFromObject * glm::vec4(centreObject, 1.0f));
    o.ambientTerm = m.ambient * frame.ambient;
    o.lightCount = static_cast<int>(frame.lights.size());
    // V from the object's centre toward the eye, which is the render origin. An object
    // centred on the eye has no direction to it; any unit V then serves, +Z is the texture's.
    const float cLen = glm::length(o.centreRender);
    o.towardEye = cLen > 0.0f ? -o.centreRender / cLen : glm::vec3(0, 0, 1);
    for (int l = 0; l < o.lightCount; ++l) {
        const DirectionalLight& light = frame.lights[static_cast<std::size_t>(l)];
        o.towardLight[l] = light.towardLight;
        o.lightColour[l] = light.colour * light.intensity;
        const HalfVector hv = halfVector(light.towardLight, o.towardEye);
        o.specWeight[l] = m.specular * hv.weight;
        o.halfVector[l] = hv.h;
        // In double: once per object, and it keeps bisector.h's 1e-6 bound for any H.
        const glm::mat3 texFromRender(frameFromDirection(glm::dvec3(hv.h)));
        o.texFromRender[l] = texFromRender;
        o.texFromObject[l] = texFromRender * o.normalRenderFromObject;
    }
    return o;
}

}  // namespace skylit::render
