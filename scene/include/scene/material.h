// Surface material as the shading modes read it: Blinn-Phong coefficients plus the
// paper's highlight threshold. Shininess selects the shared light texture (one per lobe).
#pragma once

#include <glm/vec3.hpp>

namespace skylit::scene {

struct Material {
    glm::vec3 colour{0.8f, 0.8f, 0.8f};  // linear RGB in [0,1]
    float ambient = 0.1f;                // ka
    float diffuse = 0.7f;                // kd
    float specular = 0.6f;               // ks
    float shininess = 32.0f;             // Blinn-Phong exponent s, > 0
    // The paper's rule (1): where the light-texture intensity reaches this fraction of its
    // peak, the faithful mode paints the light's colour instead of the surface's.
    float highlightThreshold = 0.9f;
};

}  // namespace skylit::scene
