// The GL backend (app/gl_backend.h): one GLSL program per shading mode, built from one
// source with the mode as a #define, per-object uniforms from render::objectLighting (the
// function render's object stage calls, so the two cannot drift apart), meshes uploaded
// once and cached by mesh id (scene/mesh.h; id 0 is uploaded for the frame and freed after
// it), and the light textures of every lobe in one RG32F texture behind one sampler.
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
    fragColour = vec4(clamp(c, 0.0, 1.0), 1.0);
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
    }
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
        for (render::ShadingMode m : render::kAllModes) {
            const std::string head = std::string("#version 330 core\n#define ") + modeDefine(m) + "\n" +
                                     interpQualifier;
            const std::string name(render::toString(m));
            Program& p = programs[static_cast<int>(m)];
            const GLuint vs = compile(GL_VERTEX_SHADER, head + kCommon + kVertex, (name + " vertex").c_str());
            const GLuint fs = compile(GL_FRAGMENT_SHADER, head + kCommon + kFragment, (name + " fragment").c_str());
            if (m == render::ShadingMode::Flat) {
                const GLuint gs = compile(GL_GEOMETRY_SHADER, head + kGeometryFlat, "flat geometry");
                p.id = link({vs, gs, fs}, name.c_str());
            } else {
                p.id = link({vs, fs}, name.c_str());
            }
            p.locate();
        }
        glGenTextures(1, &lightTexture);
        glGenFramebuffers(1, &fbo);
        glGenRenderbuffers(1, &colourRb);
        glGenRenderbuffers(1, &depthRb);
    }

    ~Impl() {
        for (auto& [id, m] : meshes) release(m);
        for (GpuMesh& g : frameOnly) release(g);
        for (Program& p : programs) glDeleteProgram(p.id);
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

    void draw(const render::FrameDesc& frame);
};

void GlRenderer::Impl::draw(const render::FrameDesc& frame) {
    ++frameCount;
    const render::Camera& cam = frame.camera;
    const float nearM = std::max(cam.nearM, 1e-6f);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 clipFromRender = render::clipFromView(cam.verticalFovRad, nearM, aspect) *
                                     glm::mat4(cam.viewFromRender);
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
    glActiveTexture(GL_TEXTURE0);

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
