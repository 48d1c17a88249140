#include "scenegen/render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/option_checks.h"
#include "scenegen/render/projection.h"
#include "scenegen/render/shaders.h"

namespace lineseg::scenegen {
namespace {

// Interleaved vertex of the triangle list; attribute locations as in shaders.cc.
struct Vertex {
  float point_in_cam[3];
  float point_in_world[3];
  float normal_in_world[3];
  float uv[2];
  uint32_t object_id;
  uint32_t material;
};

// std430 mirror of the shader's Material (vec4 members only, so no padding surprises).
struct GpuMaterial {
  float albedo_kind[4];
  float grout_noise[4];
  float tile_grout_gloss_shininess[4];
  float emission[4];
};
// The shader's texture kind (KIND of shaders::SceneVariant, Material.albedo_kind.w).
int ShaderTextureKind(TextureKind texture) {
  return texture == TextureKind::kTiles ? 1 : texture == TextureKind::kWoodGrain ? 2 : 0;
}

// Largest id the R16UI attachment holds.
constexpr int kMaxObjectId = 65535;

// Constant shadow-map depth bias, in texels (converted to depth units with the map's texel
// size): covers float rounding only; the normal offset in the shader handles the slope
// (see shaders.cc).
constexpr double kSunDepthBiasTexels = 0.02;

std::string GlString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

void CheckGlError(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    std::ostringstream s;
    s << "render: OpenGL error 0x" << std::hex << e << " " << where;
    throw Error(s.str());
  }
}

// `header` (may be empty) is prepended to `source` (for #version and #defines).
GLuint CompileShader(GLenum type, const char* header, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  const char* parts[] = {header, source};
  glShaderSource(shader, 2, parts, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    glDeleteShader(shader);
    throw Error(std::string("render: GLSL compilation of ") + name + " failed:\n" + log);
  }
  return shader;
}

GLuint LinkProgram(const char* vertex, const char* fragment_header, const char* fragment,
                   const char* name) {
  const GLuint vs = CompileShader(GL_VERTEX_SHADER, "", vertex, name);
  const GLuint fs = CompileShader(GL_FRAGMENT_SHADER, fragment_header, fragment, name);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    glDeleteProgram(program);
    throw Error(std::string("render: GLSL link of ") + name + " failed:\n" + log);
  }
  return program;
}

void CheckCamera(const Camera& c) {
  std::ostringstream s;
  if (c.width < 1 || c.height < 1 || c.width > 16384 || c.height > 16384) {
    s << "render: camera size " << c.width << "x" << c.height << " is out of range [1, 16384]";
  } else if (!(c.fx > 0.0) || !(c.fy > 0.0) || !std::isfinite(c.fx) || !std::isfinite(c.fy)) {
    s << "render: camera focal lengths fx = " << c.fx << ", fy = " << c.fy
      << " must be finite and > 0";
  } else if (!std::isfinite(c.cx) || !std::isfinite(c.cy)) {
    s << "render: camera principal point (" << c.cx << ", " << c.cy << ") is not finite";
  } else if (!(c.near_m > 0.0) || !(c.far_m > c.near_m) || !std::isfinite(c.far_m)) {
    s << "render: camera clipping planes near_m = " << c.near_m << ", far_m = " << c.far_m
      << " must satisfy 0 < near_m < far_m < inf";
  } else {
    return;
  }
  throw Error(s.str());
}

// Unit normal of a planar polygon by Newell's method (robust for any vertex count); it
// points to the side from which the vertices run counter-clockwise (world.h's front).
glm::dvec3 FaceNormal(const std::vector<glm::dvec3>& v) {
  glm::dvec3 n(0.0);
  for (size_t i = 0; i < v.size(); ++i) {
    const glm::dvec3& a = v[i];
    const glm::dvec3& b = v[(i + 1) % v.size()];
    n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                    (a.x - b.x) * (a.y + b.y));
  }
  const double len = glm::length(n);
  return len > 0.0 ? n / len : glm::dvec3(0.0, 0.0, 1.0);
}

void Copy3(const glm::dvec3& v, float* out) {
  out[0] = static_cast<float>(v.x);
  out[1] = static_cast<float>(v.y);
  out[2] = static_cast<float>(v.z);
}

// Pixels by which the CPU view-volume clip extends beyond the image: vertices then lie
// within GL's guard band, so GL clips nothing itself (see ClipToViewVolume).
constexpr double kClipMarginPx = 16.0;

void AppendFan(const std::vector<ClipVertex>& polygon, const glm::dvec3& normal,
               const WorldFace& face, std::vector<Vertex>* out) {
  auto make = [&](const ClipVertex& c) {
    Vertex v;
    Copy3(c.point_in_cam, v.point_in_cam);
    Copy3(c.point_in_world, v.point_in_world);
    Copy3(normal, v.normal_in_world);
    v.uv[0] = static_cast<float>(c.uv.x);
    v.uv[1] = static_cast<float>(c.uv.y);
    v.object_id = static_cast<uint32_t>(face.object_id);
    v.material = static_cast<uint32_t>(face.material);
    return v;
  };
  for (size_t k = 1; k + 1 < polygon.size(); ++k) {  // faces are convex: a fan
    out->push_back(make(polygon[0]));
    out->push_back(make(polygon[k]));
    out->push_back(make(polygon[k + 1]));
  }
}

// One triangle list in two ranges: first the shadow casters, whole (the sun's view is not
// the camera's), then every face clipped to the camera's view volume. Returns the number
// of vertices in the first range.
size_t BuildVertices(const World& world, const Camera& camera, bool with_casters,
                     std::vector<Vertex>* vertices) {
  vertices->clear();
  size_t num_casters = 0;
  std::vector<ClipVertex> polygon;
  for (int pass = with_casters ? 0 : 1; pass < 2; ++pass) {
    for (const WorldFace& face : world.faces) {
      if (pass == 0 && !face.casts_shadow) continue;
      polygon.clear();
      for (size_t k = 0; k < face.vertices.size(); ++k) {
        polygon.push_back({glm::dvec3(camera.cam_from_world * glm::dvec4(face.vertices[k], 1.0)),
                           face.vertices[k], face.uv[k]});
      }
      const glm::dvec3 normal = FaceNormal(face.vertices);
      AppendFan(pass == 0 ? polygon : ClipToViewVolume(polygon, camera, kClipMarginPx), normal,
                face, vertices);
    }
    if (pass == 0) num_casters = vertices->size();
  }
  return num_casters;
}

void CheckWorld(const World& world) {
  for (size_t f = 0; f < world.faces.size(); ++f) {
    const WorldFace& face = world.faces[f];
    std::ostringstream s;
    s << "render: world face " << f << " (object " << face.object_id << ")";
    if (face.vertices.size() < 3) {
      s << " has " << face.vertices.size() << " vertices; expected at least 3";
    } else if (face.uv.size() != face.vertices.size()) {
      s << " has " << face.uv.size() << " uv coordinates for " << face.vertices.size()
        << " vertices; expected one per vertex";
    } else if (face.material < 0 || face.material >= static_cast<int>(world.materials.size())) {
      s << " has material " << face.material << "; expected an index in [0, "
        << world.materials.size() << ")";
    } else if (face.object_id < 0 || face.object_id > kMaxObjectId) {
      s << " has object id " << face.object_id << "; expected [0, " << kMaxObjectId << "]";
    } else {
      continue;
    }
    throw Error(s.str());
  }
  if (world.lights.size() > static_cast<size_t>(shaders::kMaxLights)) {
    throw Error("render: the world has " + std::to_string(world.lights.size()) +
                " point lights; the renderer supports at most " +
                std::to_string(shaders::kMaxLights));
  }
  for (size_t k = 0; k < world.lights.size(); ++k) {
    if (!(world.lights[k].falloff_m > 0.0f)) {
      std::ostringstream s;
      s << "render: light " << k << " has falloff_m = " << world.lights[k].falloff_m
        << "; expected > 0";
      throw Error(s.str());
    }
  }
}

// Orthographic clip_from_world of the sun: x, y across the sun direction, depth along it
// (0 = nearest the sun). A caster can only shadow a receiver with the same x, y (the rays
// are parallel), so the x, y window is the bounding box of the shadow casters
// (vertices[0, num_casters)) intersected with that of the receivers the camera sees
// (the view-clipped rest), which keeps texels small. Depth spans both sets. Also returns
// the texel size in metres (the larger of x, y).
glm::dmat4 SunClipFromWorld(const std::vector<Vertex>& vertices, size_t num_casters,
                            const glm::dvec3& sun_direction, int map_size, double* texel_m) {
  const glm::dvec3 f = glm::normalize(sun_direction);
  const glm::dvec3 helper = std::abs(f.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  const glm::dvec3 right = glm::normalize(glm::cross(f, helper));
  const glm::dvec3 up = glm::cross(right, f);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  glm::dvec3 lo[2] = {glm::dvec3(kInf), glm::dvec3(kInf)};
  glm::dvec3 hi[2] = {glm::dvec3(-kInf), glm::dvec3(-kInf)};
  for (size_t k = 0; k < vertices.size(); ++k) {
    const float* w = vertices[k].point_in_world;
    const glm::dvec3 p(w[0], w[1], w[2]);
    const glm::dvec3 q(glm::dot(right, p), glm::dot(up, p), glm::dot(f, p));
    const int set = k < num_casters ? 0 : 1;
    lo[set] = glm::min(lo[set], q);
    hi[set] = glm::max(hi[set], q);
  }
  glm::dvec3 lo_w = glm::max(lo[0], lo[1]), hi_w = glm::min(hi[0], hi[1]);
  if (!(lo_w.x < hi_w.x && lo_w.y < hi_w.y)) {  // no caster in front of a visible receiver
    lo_w = glm::dvec3(-1.0);
    hi_w = glm::dvec3(1.0);
  }
  double depth_lo = std::min(lo[0].z, lo[1].z), depth_hi = std::max(hi[0].z, hi[1].z);
  if (!(depth_lo < depth_hi)) depth_lo = -1.0, depth_hi = 1.0;
  // Margins: a few texels across, 1 cm in depth so nothing sits exactly on the planes.
  const double extent = std::max({hi_w.x - lo_w.x, hi_w.y - lo_w.y, 1e-3});
  const double margin = 4.0 * extent / map_size;
  lo_w -= glm::dvec3(margin);
  hi_w += glm::dvec3(margin);
  depth_lo -= 0.01;
  depth_hi += 0.01;
  *texel_m = std::max(hi_w.x - lo_w.x, hi_w.y - lo_w.y) / map_size;
  // Rows of the matrix: x_ndc = 2 (right.p - lo.x) / (hi.x - lo.x) - 1, likewise y and z.
  glm::dmat4 m(0.0);
  const double sx = 2.0 / (hi_w.x - lo_w.x), sy = 2.0 / (hi_w.y - lo_w.y);
  const double sz = 2.0 / (depth_hi - depth_lo);
  for (int c = 0; c < 3; ++c) {
    m[c][0] = sx * right[c];
    m[c][1] = sy * up[c];
    m[c][2] = sz * f[c];
  }
  m[3][0] = -sx * lo_w.x - 1.0;
  m[3][1] = -sy * lo_w.y - 1.0;
  m[3][2] = -sz * depth_lo - 1.0;
  m[3][3] = 1.0;
  return m;
}

void SetMatrix(GLuint program, const char* name, const glm::dmat4& m) {
  const glm::mat4 mf(m);
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, &mf[0][0]);
}

void SetVec3(GLuint program, const char* name, const glm::dvec3& v) {
  glUniform3f(glGetUniformLocation(program, name), float(v.x), float(v.y), float(v.z));
}

// Contexts are created and destroyed one at a time, in whichever threads (eval's and
// render's workers make one each): OSMesa's context creation shares Mesa's global state.
std::mutex& ContextLifetimeMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

void CheckGalliumDriver(const char* gallium_driver) {
  if (gallium_driver == nullptr) return;
  if (!std::strcmp(gallium_driver, "llvmpipe") || !std::strcmp(gallium_driver, "softpipe")) {
    return;
  }
  throw Error(std::string("GALLIUM_DRIVER=\"") + gallium_driver +
              "\" is not supported: the OSMesa renderer runs on Mesa's software drivers "
              "only; set GALLIUM_DRIVER to llvmpipe or softpipe, or unset it (any other "
              "value crashes inside Mesa's context creation)");
}

bool PreferOneRasterThreadPerContext(int contexts) {
  if (contexts <= 1 || std::getenv("LP_NUM_THREADS") != nullptr) return false;
  return setenv("LP_NUM_THREADS", "0", /*overwrite=*/0) == 0;
}

bool RendererOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN("renderer", shadow_map_size, 16, 8192);
  return true;
}

struct Renderer::Impl {
  RendererOptions options;
  OSMesaContext context = nullptr;
  std::vector<uint8_t> default_buffer;  // 1x1 RGBA: OSMesa needs a buffer; we draw to FBOs
  std::string gl_renderer, gl_version;

  // The scene program of each shaders::SceneVariant, linked when a frame first needs it.
  std::array<GLuint, shaders::kNumSceneVariants> scene_programs{};
  GLuint shadow_program = 0;
  GLuint vao = 0, vbo = 0, materials_ssbo = 0;
  // Main pass targets, recreated when the camera size changes.
  GLuint fbo = 0, radiance_texture = 0, id_texture = 0, depth_renderbuffer = 0;
  int fbo_width = 0, fbo_height = 0;
  GLuint shadow_fbo = 0, shadow_texture = 0;

  std::vector<Vertex> vertices;  // reused between frames

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw Error("render: OSMesaMakeCurrent failed");
    }
  }
  void CreateContext();
  void CreatePipeline();
  void EnsureTargets(int width, int height);
  void EnsureShadowMap();
  void RenderShadowMap(size_t num_caster_vertices, const glm::dmat4& sun_clip_from_world);
  void UploadWorld(const World& world);
  GLuint SceneProgram(const shaders::SceneVariant& variant);
};

GLuint Renderer::Impl::SceneProgram(const shaders::SceneVariant& variant) {
  GLuint& program = scene_programs[variant.Index()];
  if (program == 0) {
    const std::string header = shaders::SceneFragmentHeader(variant);
    program = LinkProgram(shaders::kSceneVertex, header.c_str(), shaders::kSceneFragment,
                          "scene program");
  }
  return program;
}

void Renderer::Impl::CreateContext() {
  CheckGalliumDriver(std::getenv("GALLIUM_DRIVER"));
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context == nullptr) {
    throw Error(
        "render: OSMesa could not create an OpenGL 4.5 core context (the renderer's "
        "shaders are GLSL 4.50). Is libOSMesa from Mesa >= 20 with llvmpipe installed "
        "(libosmesa6-dev), and is libGL kept out of the link?");
  }
  default_buffer.assign(4, 0);
  MakeCurrent();
  gl_renderer = GlString(GL_RENDERER);
  gl_version = GlString(GL_VERSION);
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 45) {
    throw Error("render: OSMesa gave OpenGL '" + gl_version + "' (" + gl_renderer +
                "); the renderer needs a 4.5 core context");
  }
}

void Renderer::Impl::CreatePipeline() {
  shadow_program =
      LinkProgram(shaders::kShadowVertex, "", shaders::kShadowFragment, "shadow program");
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glGenBuffers(1, &materials_ssbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  const GLsizei stride = sizeof(Vertex);
  auto offset = [](size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(Vertex, point_in_cam)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        offset(offsetof(Vertex, point_in_world)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                        offset(offsetof(Vertex, normal_in_world)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, offset(offsetof(Vertex, uv)));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 1, GL_UNSIGNED_INT, stride, offset(offsetof(Vertex, object_id)));
  glEnableVertexAttribArray(5);
  glVertexAttribIPointer(5, 1, GL_UNSIGNED_INT, stride, offset(offsetof(Vertex, material)));
  // Exact, order-independent fragment results: no blending, no dithering, no MSAA (FBO
  // attachments are single-sampled).
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glDisable(GL_MULTISAMPLE);
  // Faces are one-sided (world.h). A face counter-clockwise seen from its front is
  // counter-clockwise in window coordinates too: the image's y-down flip (v) and the
  // window's y-up flip (y_w = H - v - 0.5, see projection.cc) cancel. So GL's default
  // front face (CCW) is world.h's front, and back faces are culled in the view pass.
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  CheckGlError("creating the pipeline");
}

void Renderer::Impl::EnsureTargets(int width, int height) {
  if (fbo != 0 && fbo_width == width && fbo_height == height) return;
  if (fbo != 0) {
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &radiance_texture);
    glDeleteTextures(1, &id_texture);
    glDeleteRenderbuffers(1, &depth_renderbuffer);
  }
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenTextures(1, &radiance_texture);
  glBindTexture(GL_TEXTURE_2D, radiance_texture);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, width, height);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, radiance_texture, 0);
  glGenTextures(1, &id_texture);
  glBindTexture(GL_TEXTURE_2D, id_texture);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_R16UI, width, height);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, id_texture, 0);
  glGenRenderbuffers(1, &depth_renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_renderbuffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            depth_renderbuffer);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, buffers);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("render: the " + std::to_string(width) + "x" + std::to_string(height) +
                " framebuffer (RGBA32F + R16UI + DEPTH32F) is incomplete");
  }
  fbo_width = width;
  fbo_height = height;
  CheckGlError("creating the framebuffer");
}

void Renderer::Impl::EnsureShadowMap() {
  if (shadow_fbo != 0) return;
  const int n = options.shadow_map_size;
  glGenTextures(1, &shadow_texture);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT32F, n, n);
  // Nearest texel, one comparison: no PCF, hard-edged shadows.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("render: the shadow-map framebuffer is incomplete");
  }
  CheckGlError("creating the shadow map");
}

void Renderer::Impl::RenderShadowMap(size_t num_caster_vertices,
                                     const glm::dmat4& sun_clip_from_world) {
  EnsureShadowMap();
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, options.shadow_map_size, options.shadow_map_size);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const float one = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &one);
  glDisable(GL_CULL_FACE);  // casters block the sun from both sides (world.h)
  glUseProgram(shadow_program);
  SetMatrix(shadow_program, "u_sun_clip_from_world", sun_clip_from_world);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(num_caster_vertices));
  CheckGlError("rendering the shadow map");
}

void Renderer::Impl::UploadWorld(const World& world) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(),
               GL_STREAM_DRAW);
  std::vector<GpuMaterial> materials(std::max<size_t>(1, world.materials.size()));
  for (size_t k = 0; k < world.materials.size(); ++k) {
    const Material& m = world.materials[k];
    GpuMaterial& g = materials[k];
    const float kind = static_cast<float>(ShaderTextureKind(m.texture));
    g = {{m.albedo.r, m.albedo.g, m.albedo.b, kind},
         {m.grout_albedo.r, m.grout_albedo.g, m.grout_albedo.b, m.noise_amplitude},
         {m.tile_size_m, m.grout_width_m, m.gloss, m.shininess},
         {m.emission.r, m.emission.g, m.emission.b, 0.0f}};
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, materials_ssbo);
  glBufferData(GL_SHADER_STORAGE_BUFFER, materials.size() * sizeof(GpuMaterial),
               materials.data(), GL_STREAM_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shaders::kMaterialsBinding, materials_ssbo);
  CheckGlError("uploading the world");
}

namespace {

// The scene program's camera and light uniforms.
void SetViewUniforms(GLuint p, const World& world, const Camera& camera) {
  // GL's near and far planes sit just outside the CPU clip (ClipToViewVolume), so float
  // rounding of a vertex exactly on the near plane never makes GL clip it again.
  Camera gl_camera = camera;
  gl_camera.near_m *= 1.0 - 1e-3;
  gl_camera.far_m *= 1.0 + 1e-3;
  SetMatrix(p, "u_clip_from_cam", ClipFromCam(gl_camera));
  const glm::dvec3 camera_in_world(glm::inverse(camera.cam_from_world) * glm::dvec4(0, 0, 0, 1));
  SetVec3(p, "u_camera_in_world", camera_in_world);
  SetVec3(p, "u_ambient", glm::dvec3(world.ambient));
  std::vector<glm::vec4> light_position_falloff, light_radiance;
  for (const PointLight& l : world.lights) {
    light_position_falloff.emplace_back(glm::vec3(l.position), 1.0f / (l.falloff_m * l.falloff_m));
    light_radiance.emplace_back(l.color * l.intensity, 0.0f);
  }
  const GLsizei num_lights = static_cast<GLsizei>(world.lights.size());
  glUniform1i(glGetUniformLocation(p, "u_num_lights"), num_lights);
  if (num_lights > 0) {
    glUniform4fv(glGetUniformLocation(p, "u_light_position_falloff"), num_lights,
                 &light_position_falloff[0][0]);
    glUniform4fv(glGetUniformLocation(p, "u_light_radiance"), num_lights, &light_radiance[0][0]);
  }
}

// The scene program's sun uniforms (the shadow map's projection, texel and depth bias).
void SetSunUniforms(GLuint p, const Sunlight& sun, const glm::dmat4& sun_clip_from_world,
                    double sun_texel_m) {
  SetMatrix(p, "u_sun_clip_from_world", sun_clip_from_world);
  SetVec3(p, "u_sun_direction", glm::normalize(sun.direction));
  SetVec3(p, "u_sun_radiance", glm::dvec3(sun.color * sun.intensity));
  glUniform1f(glGetUniformLocation(p, "u_sun_texel_m"), static_cast<float>(sun_texel_m));
  // Depth is linear along the sun direction in an orthographic map: metres / range.
  const double depth_range_m = 2.0 / glm::length(glm::dvec3(sun_clip_from_world[0][2],
                                                            sun_clip_from_world[1][2],
                                                            sun_clip_from_world[2][2]));
  glUniform1f(glGetUniformLocation(p, "u_sun_depth_bias"),
              static_cast<float>(kSunDepthBiasTexels * sun_texel_m / depth_range_m));
}

// The framebuffer's colour and id attachments as a RenderedView (radiance and ids; the
// image is left to the camera effects).
RenderedView ReadBackView(int w, int h) {
  // Readback: GL rows start at the bottom; flip to the image convention (row 0 on top).
  RenderedView view;
  // RGBA as stored (a plain copy in Mesa; GL_RGB would take a per-pixel conversion path).
  cv::Mat rgba(h, w, CV_32FC4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data);
  cv::Mat ids(h, w, CV_16U);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, ids.data);
  CheckGlError("reading the framebuffer back");
  // Flip rows and swap RGB -> BGR in one pass.
  view.radiance.create(h, w, CV_32FC3);
  view.ids.create(h, w, CV_16U);
  for (int j = 0; j < h; ++j) {
    const cv::Vec4f* in = rgba.ptr<cv::Vec4f>(h - 1 - j);
    cv::Vec3f* out = view.radiance.ptr<cv::Vec3f>(j);
    for (int i = 0; i < w; ++i) out[i] = cv::Vec3f(in[i][2], in[i][1], in[i][0]);
    std::memcpy(view.ids.ptr(j), ids.ptr(h - 1 - j), sizeof(uint16_t) * w);
  }
  return view;
}

}  // namespace

Renderer::Renderer() : Renderer(RendererOptions()) {}

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  impl_->options = options;
  std::lock_guard<std::mutex> lock(ContextLifetimeMutex());
  impl_->CreateContext();
  impl_->CreatePipeline();
}

Renderer::~Renderer() {
  std::lock_guard<std::mutex> lock(ContextLifetimeMutex());
  if (impl_ && impl_->context) OSMesaDestroyContext(impl_->context);
}

std::string Renderer::GlRenderer() const { return impl_->gl_renderer; }
std::string Renderer::GlVersion() const { return impl_->gl_version; }

RenderedView Renderer::Render(const World& world, const Camera& camera,
                              const CameraEffects& effects) {
  CheckCamera(camera);
  CheckWorld(world);
  std::string error;
  if (!CheckCameraEffects(effects, &error)) throw Error("render: " + error);
  Impl& im = *impl_;
  im.MakeCurrent();
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  RenderTiming timing;
  Clock::time_point t = Clock::now();
  const int w = camera.width, h = camera.height;
  const bool sun = world.sun.enabled && world.sun.intensity > 0.0f &&
                   glm::length(world.sun.direction) > 0.0;
  const size_t num_casters = BuildVertices(world, camera, sun, &im.vertices);
  glBindVertexArray(im.vao);
  im.UploadWorld(world);
  glm::dmat4 sun_clip_from_world(1.0);
  double sun_texel_m = 0.0;
  timing.geometry = ms_since(t);
  t = Clock::now();
  if (sun) {
    sun_clip_from_world = SunClipFromWorld(im.vertices, num_casters, world.sun.direction,
                                           im.options.shadow_map_size, &sun_texel_m);
    im.RenderShadowMap(num_casters, sun_clip_from_world);
    glFinish();
    timing.shadow = ms_since(t);
    t = Clock::now();
  }

  // Main pass.
  im.EnsureTargets(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  const float background[4] = {world.background.r, world.background.g, world.background.b, 1};
  const GLuint no_object[4] = {0, 0, 0, 0};
  const float far_depth = 1.0f;
  glClearBufferfv(GL_COLOR, 0, background);
  glClearBufferuiv(GL_COLOR, 1, no_object);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);

  glActiveTexture(GL_TEXTURE0 + shaders::kShadowMapUnit);
  glBindTexture(GL_TEXTURE_2D, sun ? im.shadow_texture : 0);
  // The faces in their order (so that ties of depth resolve as in one draw), in runs of
  // one program each; each program gets its uniforms before its first run.
  std::vector<shaders::SceneVariant> variant_of_material(world.materials.size());
  for (size_t k = 0; k < world.materials.size(); ++k) {
    const Material& m = world.materials[k];
    variant_of_material[k] =
        shaders::SceneVariant{sun, ShaderTextureKind(m.texture), m.gloss != 0.0f};
  }
  std::array<bool, shaders::kNumSceneVariants> uniforms_set{};
  for (size_t begin = num_casters; begin < im.vertices.size();) {
    const shaders::SceneVariant& variant = variant_of_material[im.vertices[begin].material];
    size_t end = begin + 3;
    while (end < im.vertices.size() &&
           variant_of_material[im.vertices[end].material].Index() == variant.Index()) {
      end += 3;
    }
    const GLuint p = im.SceneProgram(variant);
    glUseProgram(p);
    if (!uniforms_set[variant.Index()]) {
      SetViewUniforms(p, world, camera);
      if (sun) SetSunUniforms(p, world.sun, sun_clip_from_world, sun_texel_m);
      uniforms_set[variant.Index()] = true;
    }
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(begin), static_cast<GLsizei>(end - begin));
    begin = end;
  }
  CheckGlError("rendering the view");
  glFinish();
  timing.draw = ms_since(t);
  t = Clock::now();

  RenderedView view = ReadBackView(w, h);
  timing.readback = ms_since(t);
  t = Clock::now();
  view.image = ApplyCameraEffects(view.radiance, effects);
  timing.effects = ms_since(t);
  view.timing_ms = timing;
  return view;
}

}  // namespace lineseg::scenegen
