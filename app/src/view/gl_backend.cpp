// The GL backend (app/gl_backend.h): one GLSL program per shading mode, built from one
// source with the mode as a #define, per-object uniforms from render::objectLighting (the
// function render's object stage calls, so the two cannot drift apart), meshes uploaded
// once and cached by mesh id (scene/mesh.h; id 0 is uploaded for the frame and freed after
// it), and the light textures of every lobe in one RG32F texture behind one sampler.
// With the frame's environment on, a full-screen pass draws the sky, the sun's disc and
// the hazed ground first (with the ground's depth), from render's own BackgroundFrame and
// textures, and the objects' fragments are hazed by their distance, as render does.
#include "app/gl_backend.h"

#include <epoxy/gl.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/error.h"
#include "render/background_frame.h"
#include "render/limits.h"
#include "render/object_lighting.h"
#include "render/projection.h"

namespace skylit::app {

namespace {

// The shading code shared by every mode; MODE_* and INTERP are defined in front of it.
// Each formula is render's, in the same order of operations where it matters for rounding
// (shading.h's blinnPhong, raster_kernels.inl's kernels, geometry.cpp's attributes).
constexpr const char* kCommon = R"(
const int kMaxLights = 4;
const float kHalfVectorFade = 1e-3;
uniform mat4 clipFromObject;
uniform mat4 renderFromObject;
uniform mat3 normalRenderFromObject;
uniform mat3 texFromObject[kMaxLights];
uniform mat3 texFromRender[kMaxLights];
uniform vec3 objectHalfVector[kMaxLights];
uniform vec3 towardLight[kMaxLights];
uniform vec3 lightColour[kMaxLights];
uniform float specWeight[kMaxLights];
uniform int lightCount;
uniform vec3 colour;
uniform float ambientTerm, kd, ks, shininess, highlightThreshold;
uniform float texScale;   // sqrt(side): t.xy * texScale squared is r2 * side
uniform int lobeRow;      // this object's lobe in the shared light texture
uniform int textureSide;  // radial entries (the table has one more, dark)
uniform sampler2D lightTexture;  // r: n.H, g: (n.H)^s, one row per lobe

// halfVector() of shading.h: the half vector and its fade weight.
vec4 halfVector(vec3 l, vec3 v) {
    vec3 s = l + v;
    float len = length(s);
    if (!(len > 0.0)) return vec4(v, 0.0);
    return vec4(s / len, len < kHalfVectorFade ? len / kHalfVectorFade : 1.0);
}

vec3 blinnPhong(vec3 n, vec3 v) {
    vec3 diffuse = vec3(ambientTerm);
    vec3 spec = vec3(0.0);
    for (int i = 0; i < lightCount; ++i) {
        diffuse += kd * max(dot(n, towardLight[i]), 0.0) * lightColour[i];
        vec4 hv = halfVector(towardLight[i], v);
        spec += ks * hv.w * pow(max(dot(n, hv.xyz), 0.0), shininess) * lightColour[i];
    }
    return colour * diffuse + spec;
}

// render/src/geometry.cpp's rotateOnto: x turned by the rotation taking unit `from` onto unit `to`.
vec3 rotateOnto(vec3 x, vec3 from, vec3 to) {
    float c = dot(from, to);
    if (c < -0.985) return x;
    vec3 k = cross(from, to);
    return x * c + cross(k, x) + k * (dot(k, x) / (1.0 + c));
}

// Texture coordinates of a normal in one light's H frame, back side clamped to the rim.
vec2 texCoord(vec3 t) {
    float len = length(t);
    t = len > 0.0 ? t / len : vec3(0.0, 0.0, 1.0);
    if (t.z < 0.0) {
        float r = sqrt(t.x * t.x + t.y * t.y);
        t.xy = r > 0.0 ? t.xy / r : vec2(1.0, 0.0);
    }
    return t.xy * texScale;
}

vec2 fetchLobe(vec2 uv) {
    int k = int(min(uv.x * uv.x + uv.y * uv.y, float(textureSide)));
    return texelFetch(lightTexture, ivec2(k, lobeRow), 0).rg;
}
)";

// The background's arithmetic, shared by the background pass and the objects' haze: each
// function is render/src/background.cpp's (or sky.cpp's) of the same name, in the same
// order of operations, with texelFetch and the filtering written out so that the texels
// and weights are the CPU's. SKY_ROWS and SKY_COLUMNS are defined in front of it.
constexpr const char* kEnvironment = R"(
uniform sampler2D skyTable;  // RGB32F, SKY_COLUMNS x SKY_ROWS: render::SkyTable's texels
uniform vec3 envUp, envTowardSun;
uniform vec3 rayOrigin, rayDx, rayDy, viewForward;  // BackgroundFrame's, render frame
uniform int targetHeight;
uniform float extinctionPerM;  // 0: no haze

// SkyTable::colour: bilinear in (sqrt(cos theta), sin(gamma / 2)).
vec3 skyColour(float cosTheta, float cosGamma) {
    float fr = sqrt(clamp(cosTheta, 0.0, 1.0)) * float(SKY_ROWS - 1);
    float fc = sqrt(clamp(0.5 - 0.5 * cosGamma, 0.0, 1.0)) * float(SKY_COLUMNS - 1);
    int r0 = min(int(fr), SKY_ROWS - 2), c0 = min(int(fc), SKY_COLUMNS - 2);
    float wr = fr - float(r0), wc = fc - float(c0);
    vec3 p00 = texelFetch(skyTable, ivec2(c0, r0), 0).rgb;
    vec3 p01 = texelFetch(skyTable, ivec2(c0 + 1, r0), 0).rgb;
    vec3 p10 = texelFetch(skyTable, ivec2(c0, r0 + 1), 0).rgb;
    vec3 p11 = texelFetch(skyTable, ivec2(c0 + 1, r0 + 1), 0).rgb;
    vec3 top = p00 + (p01 - p00) * wc;
    vec3 bottom = p10 + (p11 - p10) * wc;
    return top + (bottom - top) * wr;
}

// The haze's colour: the sky at the (dipped) horizon at the view direction's angle to the sun.
vec3 horizonColour(float cg) {
    return skyColour(0.0, cg);
}

int floorToInt(float x) {
    int i = int(x);
    return i - (x < float(i) ? 1 : 0);
}

// exp(x), x in [-87, 0], to 1e-6 relative: render's fastExp, bit for bit in exact IEEE float.
float fastExp(float x) {
    x = max(x, -87.0);
    float y = x * 1.44269504;
    int fi = floorToInt(y);
    float f = y - float(fi);
    float p = 0.99999983 +
              f * (0.69315473 + f * (0.24014653 + f * (0.05583590 + f * (0.00898730 + f * 0.00187537))));
    return p * uintBitsToFloat(uint(fi + 127) << 23);
}

// The unit ray through this fragment's pixel centre: pixel (x, y) of the image, y down.
vec3 pixelRay() {
    float x = float(int(gl_FragCoord.x)), y = float(targetHeight - 1 - int(gl_FragCoord.y));
    vec3 r = rayOrigin + x * rayDx + y * rayDy;
    return r * (1.0 / sqrt(dot(r, r)));
}
)";

constexpr const char* kVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
#if defined(MODE_FLAT) || defined(MODE_GOURAUD)
INTERP out vec3 vColour;
#elif defined(MODE_PHONG)
out vec3 vNormal;
out vec3 vPosition;
#elif defined(MODE_LIGHTTEX)
INTERP out vec2 vUv[kMaxLights];
#else
INTERP out vec3 vDiffuse;
INTERP out vec2 vUv[kMaxLights];
#endif
void main() {
    vec4 p = vec4(position, 1.0);
    gl_Position = clipFromObject * p;
    vec3 pr = (renderFromObject * p).xyz;
#if defined(MODE_FLAT) || defined(MODE_GOURAUD)
    vColour = blinnPhong(normalize(normalRenderFromObject * normal), normalize(-pr));
#elif defined(MODE_PHONG)
    vNormal = normalize(normalRenderFromObject * normal);
    vPosition = pr;
#elif defined(MODE_LIGHTTEX)
    for (int l = 0; l < kMaxLights; ++l)
        vUv[l] = l < lightCount ? texCoord(texFromObject[l] * normal) : vec2(0.0);
#else
    vec3 n = normalize(normalRenderFromObject * normal);
    float len = length(pr);
    vec3 towardEye = len > 0.0 ? -pr / len : vec3(0.0, 0.0, 1.0);
    vec3 d = vec3(ambientTerm);
    for (int l = 0; l < lightCount; ++l) d += kd * max(dot(n, towardLight[l]), 0.0) * lightColour[l];
    vDiffuse = d * colour;
    for (int l = 0; l < kMaxLights; ++l) {
        vUv[l] = l < lightCount
            ? texCoord(texFromRender[l] * rotateOnto(n, halfVector(towardLight[l], towardEye).xyz,
                                                   objectHalfVector[l]))
            : vec2(0.0);
    }
#endif
}
)";

// Flat: every vertex of a face carries the mean of the face's three vertex colours, as
// render's flat mode (not GL's provoking vertex, which measured 5 dB worse there).
constexpr const char* kGeometryFlat = R"(
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
INTERP in vec3 vColour[];
flat out vec3 gColour;
void main() {
    vec3 mean = (vColour[0] + vColour[1] + vColour[2]) * (1.0 / 3.0);
    for (int k = 0; k < 3; ++k) {
        gl_Position = gl_in[k].gl_Position;
        gColour = mean;
        EmitVertex();
    }
    EndPrimitive();
}
)";

constexpr const char* kFragment = R"(
#if defined(MODE_FLAT)
flat in vec3 gColour;
#elif defined(MODE_GOURAUD)
INTERP in vec3 vColour;
#elif defined(MODE_PHONG)
in vec3 vNormal;
in vec3 vPosition;
#elif defined(MODE_LIGHTTEX)
INTERP in vec2 vUv[kMaxLights];
#else
INTERP in vec3 vDiffuse;
INTERP in vec2 vUv[kMaxLights];
#endif
out vec4 fragColour;
void main() {
#if defined(MODE_FLAT)
    vec3 c = gColour;
#elif defined(MODE_GOURAUD)
    vec3 c = vColour;
#elif defined(MODE_PHONG)
    vec3 n = vNormal * (1.0 / sqrt(dot(vNormal, vNormal)));
    vec3 v = vPosition * (-1.0 / sqrt(dot(vPosition, vPosition)));
    vec3 d = vec3(ambientTerm), s = vec3(0.0);
    for (int l = 0; l < lightCount; ++l) {
        d += max(dot(n, towardLight[l]), 0.0) * kd * lightColour[l];
        vec3 h = v + towardLight[l];
        float hl = length(h);
        float weight = hl < kHalfVectorFade ? hl / kHalfVectorFade : 1.0;
        float ndh = max(dot(n, h) / (hl > 0.0 ? hl : 1.0), 0.0);
        s += (hl > 0.0 ? ks * weight : 0.0) * pow(ndh, shininess) * lightColour[l];
    }
    vec3 c = d * colour + s;
#elif defined(MODE_LIGHTTEX)
    // The paper's rules per light: the light's colour at or above the highlight threshold,
    // else the surface colour scaled by max(t - ka, 0); the ambient term once.
    vec3 c = colour * ambientTerm;
    for (int l = 0; l < lightCount; ++l) {
        vec2 ds = fetchLobe(vUv[l]);
        float t = ds.r * kd + ds.g * specWeight[l];
        c += t >= highlightThreshold ? lightColour[l] : max(t - ambientTerm, 0.0) * (colour * lightColour[l]);
    }
#else
    vec3 c = vDiffuse;
    for (int l = 0; l < lightCount; ++l) c += fetchLobe(vUv[l]).g * specWeight[l] * lightColour[l];
#endif
    c = clamp(c, 0.0, 1.0);
    if (extinctionPerM > 0.0) {
        // render's hazeObjects: the object's colour as written (8 bits), faded toward the
        // horizon's colour by exp(-extinction * distance), the distance along the pixel's ray.
        vec3 written = floor(c * 255.0 + 0.5) * (1.0 / 255.0);
        vec3 d = pixelRay();
        float distance = 1.0 / (gl_FragCoord.w * dot(d, viewForward));
        float keep = fastExp(-extinctionPerM * distance);
        vec3 horizon = horizonColour(dot(d, envTowardSun));
        c = horizon + (written - horizon) * keep;
    }
    fragColour = vec4(clamp(c, 0.0, 1.0), 1.0);
}
)";

// The background pass: a full-screen triangle whose fragments are render's backgroundPixel
// (render/src/background.cpp): the sky from the table with the sun's disc, or the ground
// sphere, trilinearly textured at the pixel's footprint and hazed, with its depth.
constexpr const char* kBackgroundVertex = R"(
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kBackgroundFragment = R"(
uniform float nearM, pixelAngleRad, horizonMu, eyeHeightM, groundRadiusM, cosSunOuter, cosSunInner;
uniform float skyMuOffset, skyMuScale;  // render::BackgroundFrame's
uniform bool drawGround, drawSunDisc, depthZeroToOne;
uniform vec3 sunDiscColour, groundLitColour;
uniform vec2 eyeTextureM;
// render::groundTextures(): every mip level, texel for texel (fields RGB32F, detail R32F).
uniform sampler2D fieldsTexture, detailTexture;
uniform int fieldsSize, fieldsTop, detailSize, detailTop;
uniform float fieldsInvTexelM, fieldsLog2TexelM, detailInvTexelM, detailLog2TexelM;
// The detail's fade to its mean (render/background_frame.h, GroundTextures).
uniform float detailMean, detailFadeLod;
out vec4 fragColour;

// render's fastLog2: log2 to within 0.0014 for normal positive floats.
float fastLog2(float x) {
    uint bits = floatBitsToUint(x);
    float e = float(int((bits >> 23) & 0xFFu) - 127);
    float m = uintBitsToFloat((bits & 0x007FFFFFu) | 0x3F800000u);
    return e + (-2.1338866 + m * (3.0108510 + m * (-1.0295584 + m * 0.15392465)));
}

// bilinearAt of background.cpp: level `level`, wrapping in integers (the period is a power
// of two in texels), texel centres at (i + 0.5) texels.
vec3 bilinearAt(sampler2D t, int size, float invTexelM, int level, vec2 pM) {
    int s = size >> level;
    float scale = invTexelM / float(1 << level);
    float u = pM.x * scale - 0.5, v = pM.y * scale - 0.5;
    int fu = floorToInt(u), fv = floorToInt(v);
    float wu = u - float(fu), wv = v - float(fv);
    int mask = s - 1;
    int iu = fu & mask, iv = fv & mask, iu1 = (fu + 1) & mask, iv1 = (fv + 1) & mask;
    vec3 p00 = texelFetch(t, ivec2(iu, iv), level).rgb;
    vec3 p10 = texelFetch(t, ivec2(iu1, iv), level).rgb;
    vec3 p01 = texelFetch(t, ivec2(iu, iv1), level).rgb;
    vec3 p11 = texelFetch(t, ivec2(iu1, iv1), level).rgb;
    vec3 r0 = p00 + (p10 - p00) * wu;
    vec3 r1 = p01 + (p11 - p01) * wu;
    return r0 + (r1 - r0) * wv;
}

// trilinear of background.cpp: the two levels about log2(footprint / texel).
vec3 trilinear(sampler2D t, int size, int top, float invTexelM, float log2TexelM, vec2 pM, float log2Footprint) {
    float lod = clamp(log2Footprint - log2TexelM, 0.0, float(top));
    int l0 = min(int(lod), top);
    float wl = lod - float(l0);
    vec3 a = bilinearAt(t, size, invTexelM, l0, pM);
    if (wl > 0.0 && l0 < top) {
        vec3 b = bilinearAt(t, size, invTexelM, l0 + 1, pM);
        a = a + (b - a) * wl;
    }
    return a;
}

void main() {
    vec3 d = pixelRay();
    float mu = dot(d, envUp);
    float cg = dot(d, envTowardSun);
    if (!drawGround || mu >= horizonMu) {
        vec3 c = skyColour(max((mu - skyMuOffset) * skyMuScale, 0.0), cg);
        if (drawSunDisc && cg > cosSunOuter) {
            float cover = min((cg - cosSunOuter) / (cosSunInner - cosSunOuter), 1.0);
            c += (sunDiscColour - c) * cover;
        }
        fragColour = vec4(clamp(c, 0.0, 1.0), 1.0);
        gl_FragDepth = 0.0;
        return;
    }
    // The ray against the ground sphere, in the form without cancellation (evaluate()).
    float eyeH = eyeHeightM;
    float rg = groundRadiusM, rh = rg + eyeH;
    float disc = max(rh * rh * (mu * mu - horizonMu * horizonMu), 0.0);
    float t = eyeH * (2.0 * rg + eyeH) / (-rh * mu + sqrt(disc));
    float cosIncidence = max(-(rh * mu + t) / rg, 1e-4);
    float invW = 1.0 / (t * dot(d, viewForward));
    float gxw = (eyeTextureM.x + t * d.x) * invW;
    float gyw = (eyeTextureM.y + t * d.y) * invW;
    float log2Footprint = fastLog2(max(t * pixelAngleRad / cosIncidence, 1e-30));
    float w = 1.0 / invW;
    vec2 g = vec2(gxw * w, gyw * w);
    vec3 fields = trilinear(fieldsTexture, fieldsSize, fieldsTop, fieldsInvTexelM, fieldsLog2TexelM, g, log2Footprint);
    float fade = clamp(detailFadeLod + 1.0 - (log2Footprint - detailLog2TexelM), 0.0, 1.0);
    float detail = detailMean;
    if (fade > 0.0) {
        detail = trilinear(detailTexture, detailSize, detailTop, detailInvTexelM, detailLog2TexelM, g, log2Footprint).r;
        detail = detailMean + (detail - detailMean) * fade;
    }
    vec3 c = groundLitColour * fields * detail;
    if (extinctionPerM > 0.0) {
        vec3 horizon = horizonColour(cg);
        c = horizon + (c - horizon) * fastExp(-extinctionPerM * t);
    }
    fragColour = vec4(clamp(c, 0.0, 1.0), 1.0);
    float depth = nearM * invW;
    gl_FragDepth = depthZeroToOne ? depth : 0.5 * depth + 0.5;
}
)";

GLuint compile(GLenum type, const std::string& source, const char* what) {
    const GLuint s = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw std::runtime_error(std::string("GL backend: the ") + what + " shader does not compile: " + log);
    }
    return s;
}

GLuint link(std::initializer_list<GLuint> shaders, const char* what) {
    const GLuint p = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(p, s);
    glLinkProgram(p);
    for (GLuint s : shaders) glDeleteShader(s);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        throw std::runtime_error(std::string("GL backend: the ") + what + " program does not link: " + log);
    }
    return p;
}

const char* modeDefine(render::ShadingMode m) {
    switch (m) {
        case render::ShadingMode::Flat: return "MODE_FLAT";
        case render::ShadingMode::Gouraud: return "MODE_GOURAUD";
        case render::ShadingMode::Phong: return "MODE_PHONG";
        case render::ShadingMode::LightTex: return "MODE_LIGHTTEX";
        case render::ShadingMode::LightTexSplit: return "MODE_LIGHTTEX_SPLIT";
    }
    return "MODE_GOURAUD";
}

// Locations of kEnvironment's uniforms in one program, and their values for a frame.
struct EnvironmentUniforms {
    GLint skyTable = -1, envUp = -1, envTowardSun = -1, rayOrigin = -1, rayDx = -1, rayDy = -1, viewForward = -1,
          targetHeight = -1, extinctionPerM = -1;
    void locate(GLuint id) {
        auto at = [id](const char* n) { return glGetUniformLocation(id, n); };
        skyTable = at("skyTable");
        envUp = at("envUp");
        envTowardSun = at("envTowardSun");
        rayOrigin = at("rayOrigin");
        rayDx = at("rayDx");
        rayDy = at("rayDy");
        viewForward = at("viewForward");
        targetHeight = at("targetHeight");
        extinctionPerM = at("extinctionPerM");
    }
    // For the bound program; without an environment the haze is off (extinction 0).
    void set(const render::BackgroundFrame* bg, int height, GLint skyUnit) const {
        glUniform1f(extinctionPerM, bg ? bg->extinctionPerM : 0.0f);
        if (!bg) return;
        glUniform1i(skyTable, skyUnit);
        glUniform3fv(envUp, 1, glm::value_ptr(bg->env.up));
        glUniform3fv(envTowardSun, 1, glm::value_ptr(bg->env.towardSun));
        glUniform3fv(rayOrigin, 1, glm::value_ptr(bg->rayOrigin));
        glUniform3fv(rayDx, 1, glm::value_ptr(bg->rayDx));
        glUniform3fv(rayDy, 1, glm::value_ptr(bg->rayDy));
        glUniform3fv(viewForward, 1, glm::value_ptr(bg->viewForward));
        glUniform1i(targetHeight, height);
    }
};

// The background program's own uniforms (kBackgroundFragment).
struct BackgroundProgram {
    GLuint id = 0;
    EnvironmentUniforms env;
    GLint nearM, pixelAngleRad, horizonMu, eyeHeightM, groundRadiusM, cosSunOuter, cosSunInner, drawGround, drawSunDisc,
        depthZeroToOne, sunDiscColour, groundLitColour, eyeTextureM, fieldsTexture, detailTexture, fieldsSize,
        fieldsTop, detailSize, detailTop, fieldsInvTexelM, fieldsLog2TexelM, detailInvTexelM, detailLog2TexelM,
        detailMean, detailFadeLod, skyMuOffset, skyMuScale;
    void locate() {
        env.locate(id);
        auto at = [this](const char* n) { return glGetUniformLocation(id, n); };
        nearM = at("nearM");
        pixelAngleRad = at("pixelAngleRad");
        horizonMu = at("horizonMu");
        eyeHeightM = at("eyeHeightM");
        groundRadiusM = at("groundRadiusM");
        cosSunOuter = at("cosSunOuter");
        cosSunInner = at("cosSunInner");
        drawGround = at("drawGround");
        drawSunDisc = at("drawSunDisc");
        depthZeroToOne = at("depthZeroToOne");
        sunDiscColour = at("sunDiscColour");
        groundLitColour = at("groundLitColour");
        eyeTextureM = at("eyeTextureM");
        fieldsTexture = at("fieldsTexture");
        detailTexture = at("detailTexture");
        fieldsSize = at("fieldsSize");
        fieldsTop = at("fieldsTop");
        detailSize = at("detailSize");
        detailTop = at("detailTop");
        fieldsInvTexelM = at("fieldsInvTexelM");
        fieldsLog2TexelM = at("fieldsLog2TexelM");
        detailInvTexelM = at("detailInvTexelM");
        detailLog2TexelM = at("detailLog2TexelM");
        detailMean = at("detailMean");
        detailFadeLod = at("detailFadeLod");
        skyMuOffset = at("skyMuOffset");
        skyMuScale = at("skyMuScale");
    }
};

// Texture units: 0 the light texture (bound per object), then the background's.
constexpr GLint kSkyUnit = 1, kFieldsUnit = 2, kDetailUnit = 3;

// A MipTexture's levels, texel for texel, as one texture (fetched, never filtered by GL).
void uploadMips(GLuint texture, const render::MipTexture& t) {
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    const bool rgb = t.channels == 3;
    for (std::size_t l = 0; l < t.levels.size(); ++l) {
        const GLsizei side = t.size >> l;
        glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), rgb ? GL_RGB32F : GL_R32F, side, side, 0,
                     rgb ? GL_RGB : GL_RED, GL_FLOAT, t.levels[l].data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(t.levels.size()) - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

// Uniform locations of one program, looked up once.
struct Program {
    GLuint id = 0;
    GLint clipFromObject, renderFromObject, normalRenderFromObject, texFromObject, texFromRender, objectHalfVector,
        towardLight, lightColour, specWeight, lightCount, colour, ambientTerm, kd, ks, shininess, highlightThreshold,
        texScale, lobeRow, textureSide, lightTexture;
    void locate() {
        auto at = [this](const char* n) { return glGetUniformLocation(id, n); };
        clipFromObject = at("clipFromObject");
        renderFromObject = at("renderFromObject");
        normalRenderFromObject = at("normalRenderFromObject");
        texFromObject = at("texFromObject");
        texFromRender = at("texFromRender");
        objectHalfVector = at("objectHalfVector");
        towardLight = at("towardLight");
        lightColour = at("lightColour");
        specWeight = at("specWeight");
        lightCount = at("lightCount");
        colour = at("colour");
        ambientTerm = at("ambientTerm");
        kd = at("kd");
        ks = at("ks");
        shininess = at("shininess");
        highlightThreshold = at("highlightThreshold");
        texScale = at("texScale");
        lobeRow = at("lobeRow");
        textureSide = at("textureSide");
        lightTexture = at("lightTexture");
        env.locate(id);
    }
    EnvironmentUniforms env;
};

struct GpuMesh {
    GLuint vao = 0, positions = 0, normals = 0, indices = 0;
    GLsizei indexCount = 0;
    glm::vec3 centre{0.0f};       // of render::boundingSphere, object frame: where V is taken from
    std::uint64_t lastFrame = 0;  // the frame that last drew it, for eviction
};

void release(GpuMesh& g) {
    glDeleteVertexArrays(1, &g.vao);
    const GLuint buffers[3] = {g.positions, g.normals, g.indices};
    glDeleteBuffers(3, buffers);
    g = GpuMesh{};
}

// Ids are never reused, so meshes that come and go would hold GPU memory for good: beyond
// kMeshesKept cached meshes, those no frame drew in the last kEvictAfterFrames give their
// buffers back. Up to kMeshesKept stay however long unused (a hidden object's mesh is not
// uploaded again when it shows).
constexpr std::size_t kMeshesKept = 256;
constexpr std::uint64_t kEvictAfterFrames = 600;

}  // namespace

struct GlRenderer::Impl {
    render::Interp interp;
    render::LightTextureBank bank;
    Program programs[5];
    // Keyed by mesh id, never by address: a mesh freed and another made at its address
    // would otherwise be drawn from the first one's buffers.
    std::unordered_map<std::uint64_t, GpuMesh> meshes;
    std::vector<GpuMesh> frameOnly;  // this frame's meshes with id 0, freed after it
    std::uint64_t frameCount = 0;
    std::map<float, int> lobeRows;  // shininess -> row of the shared light texture
    GLuint lightTexture = 0;
    // The background (render/background_frame.h): its constants kept across frames, so the
    // sky table is rebuilt (and uploaded) only when the sun's elevation moves.
    BackgroundProgram background;
    render::BackgroundFrame backgroundFrame;
    GLuint skyTexture = 0, fieldsTexture = 0, detailTexture = 0, backgroundVao = 0;
    long uploadedSkyKey = 0;
    float uploadedSkyTurbidity = -1.0f;  // no table uploaded yet
    bool groundUploaded = false;
    GLuint fbo = 0, colourRb = 0, depthRb = 0;
    int width = 0, height = 0;
    bool clipControl = false;

    Impl(render::Interp i, const render::LightTextureDesc& t) : interp(i), bank(t) {
        if (t.layout != render::TextureLayout::Radial) {
            throw InputError("the GL backend supports the radial light-texture layout only (got " +
                             std::string(render::toString(t.layout)) + ")");
        }
        clipControl = epoxy_gl_version() >= 45 || epoxy_has_gl_extension("GL_ARB_clip_control");
        const std::string interpQualifier = interp == render::Interp::Affine ? "#define INTERP noperspective\n"
                                                                             : "#define INTERP smooth\n";
        const std::string skySize = "#define SKY_ROWS " + std::to_string(render::SkyTable::kRows) +
                                    "\n#define SKY_COLUMNS " + std::to_string(render::SkyTable::kColumns) + "\n";
        for (render::ShadingMode m : render::kAllModes) {
            const std::string head = std::string("#version 330 core\n#define ") + modeDefine(m) + "\n" +
                                     interpQualifier;
            const std::string name(render::toString(m));
            Program& p = programs[static_cast<int>(m)];
            const GLuint vs = compile(GL_VERTEX_SHADER, head + kCommon + kVertex, (name + " vertex").c_str());
            const GLuint fs = compile(GL_FRAGMENT_SHADER, head + skySize + kCommon + kEnvironment + kFragment,
                                      (name + " fragment").c_str());
            if (m == render::ShadingMode::Flat) {
                const GLuint gs = compile(GL_GEOMETRY_SHADER, head + kGeometryFlat, "flat geometry");
                p.id = link({vs, gs, fs}, name.c_str());
            } else {
                p.id = link({vs, fs}, name.c_str());
            }
            p.locate();
        }
        const std::string head = "#version 330 core\n" + skySize;
        background.id = link(
            {compile(GL_VERTEX_SHADER, head + kBackgroundVertex, "background vertex"),
             compile(GL_FRAGMENT_SHADER, head + kEnvironment + kBackgroundFragment, "background fragment")},
            "background");
        background.locate();
        glGenTextures(1, &skyTexture);
        glGenTextures(1, &fieldsTexture);
        glGenTextures(1, &detailTexture);
        glGenVertexArrays(1, &backgroundVao);
        glGenTextures(1, &lightTexture);
        glGenFramebuffers(1, &fbo);
        glGenRenderbuffers(1, &colourRb);
        glGenRenderbuffers(1, &depthRb);
    }

    ~Impl() {
        for (auto& [id, m] : meshes) release(m);
        for (GpuMesh& g : frameOnly) release(g);
        for (Program& p : programs) glDeleteProgram(p.id);
        glDeleteProgram(background.id);
        const GLuint textures[3] = {skyTexture, fieldsTexture, detailTexture};
        glDeleteTextures(3, textures);
        glDeleteVertexArrays(1, &backgroundVao);
        glDeleteTextures(1, &lightTexture);
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &colourRb);
        glDeleteRenderbuffers(1, &depthRb);
    }

    void resize(int w, int h) {
        if (w == width && h == height) return;
        if (w < 1 || h < 1 || w > render::kMaxTargetPx || h > render::kMaxTargetPx)
            throw InputError("GL target " + std::to_string(w) + "x" + std::to_string(h) + ": expected 1.." +
                             std::to_string(render::kMaxTargetPx) + " pixels per side");
        width = w;
        height = h;
        glBindRenderbuffer(GL_RENDERBUFFER, colourRb);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, depthRb);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colourRb);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthRb);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("GL backend: the offscreen framebuffer is incomplete");
    }

    // The mesh's buffers, uploaded now unless its id is cached. Returned by value: the
    // containers may move their elements on the next upload.
    GpuMesh upload(const scene::TriangleMesh& mesh) {
        if (mesh.id != 0) {
            auto it = meshes.find(mesh.id);
            if (it != meshes.end()) {
                it->second.lastFrame = frameCount;
                return it->second;
            }
        }
        if (mesh.normals.size() != mesh.positions.size() || mesh.indices.size() % 3 != 0)
            throw InputError("mesh '" + mesh.name + "' has inconsistent arrays (" +
                             std::to_string(mesh.positions.size()) + " positions, " +
                             std::to_string(mesh.normals.size()) + " normals, " + std::to_string(mesh.indices.size()) +
                             " indices); expected a normal per position and three indices per triangle");
        GpuMesh g;
        g.centre = render::boundingSphere(mesh).centre;
        glGenVertexArrays(1, &g.vao);
        glBindVertexArray(g.vao);
        auto buffer = [](GLenum target, GLuint& id, const void* data, std::size_t bytes) {
            glGenBuffers(1, &id);
            glBindBuffer(target, id);
            glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
        };
        buffer(GL_ARRAY_BUFFER, g.positions, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        glEnableVertexAttribArray(0);
        buffer(GL_ARRAY_BUFFER, g.normals, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        glEnableVertexAttribArray(1);
        buffer(GL_ELEMENT_ARRAY_BUFFER, g.indices, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
        g.indexCount = static_cast<GLsizei>(mesh.indices.size());
        glBindVertexArray(0);
        g.lastFrame = frameCount;
        if (mesh.id == 0) frameOnly.push_back(g);
        else meshes.emplace(mesh.id, g);
        return g;
    }

    // After a frame: free its id-0 meshes (GL keeps what queued draws still use) and, now
    // and then, cached meshes no recent frame drew.
    void endFrame() {
        for (GpuMesh& g : frameOnly) release(g);
        frameOnly.clear();
        if (meshes.size() > kMeshesKept && frameCount % kEvictAfterFrames == 0) {
            for (auto it = meshes.begin(); it != meshes.end();) {
                if (frameCount - it->second.lastFrame <= kEvictAfterFrames) {
                    ++it;
                    continue;
                }
                release(it->second);
                it = meshes.erase(it);
            }
        }
    }

    // The row of lobe `shininess`, re-uploading the shared texture when a lobe is new. The
    // rows are the bank's own float tables, so a texel here is the renderer's texel.
    int lobeRow(float shininess) {
        auto it = lobeRows.find(shininess);
        if (it != lobeRows.end()) return it->second;
        const int row = static_cast<int>(lobeRows.size());
        lobeRows.emplace(shininess, row);
        const int cols = bank.get(shininess).entries() + 1;  // + the dark pad entry
        std::vector<float> rg(static_cast<std::size_t>(cols) * 2 * lobeRows.size());
        for (const auto& [s, r] : lobeRows) {
            const render::LightTexture& t = bank.get(s);
            for (int k = 0; k < cols; ++k) {
                const std::size_t at = (static_cast<std::size_t>(r) * cols + k) * 2;
                const bool f32 = t.desc().format == render::TextureFormat::F32;
                rg[at] = f32 ? t.diffuseF32()[k] : static_cast<float>(t.diffuseU8()[k]) * (1.0f / 255.0f);
                rg[at + 1] = f32 ? t.specularF32()[k] : static_cast<float>(t.specularU8()[k]) * (1.0f / 255.0f);
            }
        }
        glBindTexture(GL_TEXTURE_2D, lightTexture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, cols, static_cast<GLsizei>(lobeRows.size()), 0, GL_RG, GL_FLOAT,
                     rg.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        return row;
    }

    void drawBackground(const render::FrameDesc& frame);
    void draw(const render::FrameDesc& frame);
};

// The frame's background constants (render's prepareBackground), the textures uploaded
// where they changed, and the full-screen pass, which writes every pixel's colour and depth.
void GlRenderer::Impl::drawBackground(const render::FrameDesc& frame) {
    render::BackgroundFrame& bg = backgroundFrame;
    render::prepareBackground(frame, width, height, bg);
    if (bg.skyKey != uploadedSkyKey || bg.skyTurbidity != uploadedSkyTurbidity) {
        glBindTexture(GL_TEXTURE_2D, skyTexture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, render::SkyTable::kColumns, render::SkyTable::kRows, 0, GL_RGB,
                     GL_FLOAT, bg.sky.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        uploadedSkyKey = bg.skyKey;
        uploadedSkyTurbidity = bg.skyTurbidity;
    }
    const render::GroundTextures& ground = render::groundTextures();
    if (!groundUploaded) {
        uploadMips(fieldsTexture, ground.fields);
        uploadMips(detailTexture, ground.detail);
        groundUploaded = true;
    }
    glActiveTexture(GL_TEXTURE0 + kSkyUnit);
    glBindTexture(GL_TEXTURE_2D, skyTexture);
    glActiveTexture(GL_TEXTURE0 + kFieldsUnit);
    glBindTexture(GL_TEXTURE_2D, fieldsTexture);
    glActiveTexture(GL_TEXTURE0 + kDetailUnit);
    glBindTexture(GL_TEXTURE_2D, detailTexture);
    glActiveTexture(GL_TEXTURE0);

    const BackgroundProgram& p = background;
    const render::Environment& env = bg.env;
    glUseProgram(p.id);
    p.env.set(&bg, height, kSkyUnit);
    glUniform1f(p.nearM, bg.nearM);
    glUniform1f(p.pixelAngleRad, bg.pixelAngleRad);
    glUniform1f(p.horizonMu, bg.horizonMu);
    glUniform1f(p.skyMuOffset, bg.skyMuOffset);
    glUniform1f(p.skyMuScale, bg.skyMuScale);
    glUniform1f(p.eyeHeightM, std::max(env.eyeHeightM, 0.01f));  // as render clamps it
    glUniform1f(p.groundRadiusM, env.groundRadiusM);
    glUniform1f(p.cosSunOuter, bg.cosSunOuter);
    glUniform1f(p.cosSunInner, bg.cosSunInner);
    glUniform1i(p.drawGround, env.drawGround ? 1 : 0);
    glUniform1i(p.drawSunDisc, env.drawSunDisc ? 1 : 0);
    glUniform1i(p.depthZeroToOne, clipControl ? 1 : 0);
    glUniform3fv(p.sunDiscColour, 1, glm::value_ptr(env.sunDiscColour));
    glUniform3fv(p.groundLitColour, 1, glm::value_ptr(env.groundLitColour));
    glUniform2fv(p.eyeTextureM, 1, glm::value_ptr(env.eyeTextureM));
    glUniform1i(p.fieldsTexture, kFieldsUnit);
    glUniform1i(p.detailTexture, kDetailUnit);
    auto mips = [](GLint size, GLint top, GLint inv, GLint log2, const render::MipTexture& t) {
        glUniform1i(size, t.size);
        glUniform1i(top, static_cast<GLint>(t.levels.size()) - 1);
        glUniform1f(inv, t.invTexelM);
        glUniform1f(log2, t.log2TexelM);
    };
    mips(p.fieldsSize, p.fieldsTop, p.fieldsInvTexelM, p.fieldsLog2TexelM, ground.fields);
    mips(p.detailSize, p.detailTop, p.detailInvTexelM, p.detailLog2TexelM, ground.detail);
    glUniform1f(p.detailMean, ground.detailMean);
    glUniform1f(p.detailFadeLod, render::kDetailFadeLod);
    // Every pixel is written, its depth too (0 for the sky, as the clear).
    glDepthFunc(GL_ALWAYS);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(backgroundVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glEnable(GL_CULL_FACE);
    glDepthFunc(GL_GREATER);
}

void GlRenderer::Impl::draw(const render::FrameDesc& frame) {
    ++frameCount;
    const render::Camera& cam = frame.camera;
    const float nearM = std::max(cam.nearM, 1e-6f);
    const glm::mat4 clipFromRender = render::clipFromView(cam, nearM, width, height) * glm::mat4(cam.viewFromRender);
    const int lightCount = static_cast<int>(frame.lights.size());
    if (lightCount > render::kMaxLights)
        throw InputError(std::to_string(lightCount) + " lights in the frame; expected at most " +
                         std::to_string(render::kMaxLights));

    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    if (clipControl) glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glClearColor(frame.clearColour.r, frame.clearColour.g, frame.clearColour.b, 1.0f);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const bool environment = frame.environment.enabled;
    if (environment) drawBackground(frame);
    glActiveTexture(GL_TEXTURE0);
    // The objects' haze (kFragment), per program once a frame: off without an environment.
    for (const Program& p : programs) {
        glUseProgram(p.id);
        p.env.set(environment ? &backgroundFrame : nullptr, height, kSkyUnit);
    }

    for (const render::DrawItem& item : frame.items) {
        if (!item.mesh) throw InputError("draw item has no mesh; expected one per item");
        if (item.mesh->indices.empty()) continue;
        const GpuMesh g = upload(*item.mesh);
        const Program& p = programs[static_cast<int>(item.mode)];
        const scene::Material& m = item.material;
        const bool textured = item.mode == render::ShadingMode::LightTex ||
                              item.mode == render::ShadingMode::LightTexSplit;
        const int row = textured ? lobeRow(m.shininess) : 0;
        glUseProgram(p.id);
        const glm::mat4 clipFromObject = clipFromRender * item.renderFromObject;
        const render::ObjectLighting o = render::objectLighting(frame, item, g.centre);
        glUniformMatrix4fv(p.clipFromObject, 1, GL_FALSE, glm::value_ptr(clipFromObject));
        glUniformMatrix4fv(p.renderFromObject, 1, GL_FALSE, glm::value_ptr(item.renderFromObject));
        glUniformMatrix3fv(p.normalRenderFromObject, 1, GL_FALSE, glm::value_ptr(o.normalRenderFromObject));
        // Arrays of at least one: a frame without lights still sets a defined uniform.
        const GLsizei n = std::max(lightCount, 1);
        glUniformMatrix3fv(p.texFromObject, n, GL_FALSE, glm::value_ptr(o.texFromObject[0]));
        glUniformMatrix3fv(p.texFromRender, n, GL_FALSE, glm::value_ptr(o.texFromRender[0]));
        glUniform3fv(p.objectHalfVector, n, glm::value_ptr(o.halfVector[0]));
        glUniform3fv(p.towardLight, n, glm::value_ptr(o.towardLight[0]));
        glUniform3fv(p.lightColour, n, glm::value_ptr(o.lightColour[0]));
        glUniform1fv(p.specWeight, n, o.specWeight);
        glUniform1i(p.lightCount, lightCount);
        glUniform3fv(p.colour, 1, glm::value_ptr(m.colour));
        glUniform1f(p.ambientTerm, o.ambientTerm);
        glUniform1f(p.kd, m.diffuse);
        glUniform1f(p.ks, m.specular);
        glUniform1f(p.shininess, m.shininess);
        glUniform1f(p.highlightThreshold, m.highlightThreshold);
        if (textured) {
            const render::LightTexture& t = bank.get(m.shininess);
            glBindTexture(GL_TEXTURE_2D, lightTexture);
            glUniform1i(p.lightTexture, 0);
            glUniform1f(p.texScale, std::sqrt(static_cast<float>(t.side())));
            glUniform1i(p.textureSide, t.side());
            glUniform1i(p.lobeRow, row);
        }
        glBindVertexArray(g.vao);
        glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    if (clipControl) glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glFinish();
    endFrame();
}

GlRenderer::GlRenderer(render::Interp interp, const render::LightTextureDesc& texture)
    : impl_(std::make_unique<Impl>(interp, texture)) {}
GlRenderer::~GlRenderer() = default;

void GlRenderer::render(const render::FrameDesc& frame, int width, int height) {
    impl_->resize(width, height);
    impl_->draw(frame);
}

void GlRenderer::blitToWindow() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, impl_->width, impl_->height, 0, 0, impl_->width, impl_->height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

namespace {
std::vector<std::uint32_t> readBoundFramebuffer(int w, int h) {
    std::vector<std::uint32_t> bottomUp(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    std::vector<std::uint32_t> out(bottomUp.size());
    const auto row = static_cast<std::size_t>(w);
    for (int y = 0; y < h; ++y) {
        std::memcpy(out.data() + static_cast<std::size_t>(y) * row,
                    bottomUp.data() + static_cast<std::size_t>(h - 1 - y) * row, row * sizeof(std::uint32_t));
    }
    // A default framebuffer without alpha reads back 1.0; an RGBA8 one holds the 1.0 we wrote.
    return out;
}
}  // namespace

std::vector<std::uint32_t> GlRenderer::readFrame() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->fbo);
    auto out = readBoundFramebuffer(impl_->width, impl_->height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return out;
}

int GlRenderer::width() const {
    return impl_->width;
}
int GlRenderer::height() const {
    return impl_->height;
}
bool GlRenderer::reversedZExact() const {
    return impl_->clipControl;
}

std::string GlRenderer::driverDescription() {
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "?");
    };
    return "GL " + str(GL_VERSION) + ", " + str(GL_RENDERER);
}

std::vector<std::uint32_t> readWindowPixels(int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    return readBoundFramebuffer(width, height);
}

// ---- presenting a software frame -------------------------------------------------------

struct FramePresenter::Impl {
    GLuint program = 0, texture = 0, vao = 0;
    GLint heightLoc = -1;
    int width = 0, height = 0;
};

FramePresenter::FramePresenter() : impl_(std::make_unique<Impl>()) {
    // A full-screen triangle from gl_VertexID; each window pixel fetches its own texel, so
    // the presentation is exact whatever the driver's filtering.
    const char* vs = R"(#version 330 core
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})";
    const char* fs = R"(#version 330 core
uniform sampler2D frame;
uniform int frameHeight;
out vec4 colour;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    colour = texelFetch(frame, ivec2(p.x, frameHeight - 1 - p.y), 0);
})";
    impl_->program = link(
        {compile(GL_VERTEX_SHADER, vs, "present vertex"), compile(GL_FRAGMENT_SHADER, fs, "present fragment")},
        "present");
    impl_->heightLoc = glGetUniformLocation(impl_->program, "frameHeight");
    glGenTextures(1, &impl_->texture);
    glGenVertexArrays(1, &impl_->vao);
}

FramePresenter::~FramePresenter() {
    glDeleteProgram(impl_->program);
    glDeleteTextures(1, &impl_->texture);
    glDeleteVertexArrays(1, &impl_->vao);
}

void FramePresenter::present(const std::uint32_t* rgba, int width, int height) {
    Impl& s = *impl_;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, s.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (width != s.width || height != s.height) {
        s.width = width;
        s.height = height;
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glUseProgram(s.program);
    glUniform1i(s.heightLoc, height);
    glBindVertexArray(s.vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace skylit::app
