// The renderer: a shadow pass for the key light, then the background gradient and the meshes into
// a multisampled sRGB framebuffer (screen-space ambient occlusion over the opaque ones, weighted
// blended OIT for the translucent ones), resolved and read back top to bottom.
#include "render/renderer.h"

#include <malloc.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "core/warning.h"
#include "render/embedded_shaders.h"
#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/shader_program.h"

namespace unfurl {
namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 8192;
constexpr int kMaxMsaa = 16;
constexpr int kMaxLights = 8;  // must match kMaxLights in shaders/mesh.frag
constexpr int kShadowMapSize = 2048;
constexpr GLuint kShadowTextureUnit = 0;
// the full-screen passes' inputs (unit 0 stays the shadow map's)
constexpr GLuint kAccumMsUnit = 1, kRevealMsUnit = 2, kAccumUnit = 3, kRevealUnit = 4;
constexpr GLuint kAoDepthUnit = 5, kAoRawUnit = 6, kAoUnit = 7;

// Ambient occlusion: the radius of the neighbourhood that occludes (world mm: a rib's depth,
// the gap between a rib root and the hub), how strongly, and the blur's depth tolerance
constexpr float kAoRadiusMm = 60.0f;
constexpr float kAoStrength = 2.0f;
constexpr float kAoBlurToleranceMm = 20.0f;

// llvmpipe's indexed draws allocate and free large scratch buffers every frame; with glibc's
// default thresholds those are trimmed or unmapped and faulted back in (about 10 us a page),
// which measured 174 ms a frame instead of 68 ms at 1080p (the project's perf notes). Raising
// both thresholds keeps that memory in the heap; it changes no pixel. Once per process; a
// refusal (mallopt returning 0) only costs speed, so it is not an error.
void TuneMallocOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  });
}

std::string Hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", value);
  return text;
}

// column-major float copy of a double matrix, for glUniformMatrix4fv
std::array<GLfloat, 16> ToFloat(const Eigen::Matrix4d& m) {
  std::array<GLfloat, 16> out{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r)
      out[static_cast<std::size_t>(c * 4 + r)] = static_cast<GLfloat>(m(r, c));
  }
  return out;
}

// Pose of the world in the camera frame C: x right, y up, z back toward the eye (right-handed,
// looking along -z). An eye on its target is a bug (InternalError): CheckViewCamera refused it.
Eigen::Matrix4d CameraFromWorld(const Camera& camera) {
  const Eigen::Vector3d back_W = camera.p_WEye - camera.p_WTarget;
  // a scene's camera is checked where it is made (CheckViewCamera, animate/camera_path.h), with the
  // view's line: one that gets here bad is a bug
  UNFURL_CHECK(back_W.norm() >= 1e-9);
  const Eigen::Vector3d z_W = back_W.normalized();
  Eigen::Vector3d up_W = camera.up_W;
  // an up parallel to the view direction leaves roll undefined: borrow another axis
  if (up_W.cross(z_W).norm() < 1e-9 * std::max(up_W.norm(), 1.0)) {
    up_W = std::abs(z_W.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  }
  const Eigen::Vector3d x_W = up_W.cross(z_W).normalized();
  const Eigen::Vector3d y_W = z_W.cross(x_W);
  Eigen::Matrix3d R_CW;
  R_CW.row(0) = x_W.transpose();
  R_CW.row(1) = y_W.transpose();
  R_CW.row(2) = z_W.transpose();
  Eigen::Matrix4d X_CW = Eigen::Matrix4d::Identity();
  X_CW.topLeftCorner<3, 3>() = R_CW;
  X_CW.topRightCorner<3, 1>() = -R_CW * camera.p_WEye;
  return X_CW;
}

// OpenGL perspective or orthographic projection, camera frame C to clip space D (depth -1 at
// near, +1 at far). A field of view outside (0, 180) degrees, a non-positive orthographic height
// or near/far out of order is a bug (InternalError): CheckViewCamera refused them.
Eigen::Matrix4d ClipFromCamera(const Camera& camera, double aspect) {
  if (camera.orthographic) {
    const double h = camera.ortho_half_height_mm;
    UNFURL_CHECK(h > 0.0 && std::isfinite(h));
    UNFURL_CHECK(camera.far_mm > camera.near_mm);
    const double n = camera.near_mm, fa = camera.far_mm;
    Eigen::Matrix4d T_DC = Eigen::Matrix4d::Identity();
    T_DC(0, 0) = 1.0 / (h * aspect);
    T_DC(1, 1) = 1.0 / h;
    T_DC(2, 2) = -2.0 / (fa - n);
    T_DC(2, 3) = -(fa + n) / (fa - n);
    return T_DC;
  }
  UNFURL_CHECK(camera.fov_y_deg > 0.0 && camera.fov_y_deg < 180.0);
  UNFURL_CHECK(camera.near_mm > 0.0 && camera.far_mm > camera.near_mm);
  const double f = 1.0 / std::tan(camera.fov_y_deg * M_PI / 360.0);
  const double n = camera.near_mm;
  const double fa = camera.far_mm;
  Eigen::Matrix4d T_DC = Eigen::Matrix4d::Zero();
  T_DC(0, 0) = f / aspect;
  T_DC(1, 1) = f;
  T_DC(2, 2) = (fa + n) / (n - fa);
  T_DC(2, 3) = 2.0 * fa * n / (n - fa);
  T_DC(3, 2) = -1.0;
  return T_DC;
}

struct GpuMesh {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  GLsizei index_count = 0;
  Eigen::AlignedBox3f bounds_M;  // empty for an empty mesh
  bool frame_only = false;       // a DrawItem::frame_mesh: deleted when the frame is done
  bool vertex_colors = false;    // the buffer holds a colour per vertex
};

// A mesh's edges for feature lines, corners joined by position: each with the normals of the one
// or two faces on it. An edge is always drawn when it is open, shared by more than two faces or a
// crease; otherwise when it is on the silhouette (one face toward the eye, the other away).
struct MeshEdges {
  struct Edge {
    Eigen::Vector3f a, b;
    Eigen::Vector3f n1, n2;  // n2 zero for an open edge
    bool always = false;
  };
  std::vector<Edge> edges;
};

constexpr double kCreaseDeg = 30.0;  // faces meeting at more than this draw their edge

MeshEdges FindEdges(const TriangleMesh& m) {
  // corners joined by exact position, then each edge's faces
  std::map<std::array<float, 3>, std::uint32_t> id_of;
  std::vector<std::uint32_t> id(m.positions_mm.size());
  for (std::size_t v = 0; v < m.positions_mm.size(); ++v) {
    const Eigen::Vector3f& p = m.positions_mm[v];
    id[v] = id_of.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(id_of.size())).first->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> faces_of;
  std::vector<Eigen::Vector3f> normal(m.indices.size() / 3);
  for (std::size_t t = 0; t < normal.size(); ++t) {
    const std::uint32_t i[3] = {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
    normal[t] = (m.positions_mm[i[1]] - m.positions_mm[i[0]]).cross(m.positions_mm[i[2]] - m.positions_mm[i[0]]);
    if (normal[t].norm() < 1e-12f) continue;  // a degenerate face has no side
    normal[t].normalize();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = id[i[k]], b = id[i[(k + 1) % 3]];
      faces_of[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  }
  std::vector<Eigen::Vector3f> position(id_of.size());
  for (std::size_t v = 0; v < m.positions_mm.size(); ++v) position[id[v]] = m.positions_mm[v];
  const float cos_crease = static_cast<float>(std::cos(kCreaseDeg * M_PI / 180.0));
  MeshEdges out;
  for (const auto& [key, faces] : faces_of) {
    MeshEdges::Edge e;
    e.a = position[key.first];
    e.b = position[key.second];
    e.n1 = normal[faces[0]];
    e.n2 = faces.size() == 2 ? normal[faces[1]] : Eigen::Vector3f::Zero();
    e.always = faces.size() != 2 || e.n1.dot(e.n2) < cos_crease;
    out.edges.push_back(e);
  }
  return out;
}

struct MeshUniforms {
  GLint X_WM = -1;
  GLint T_DW = -1;
  GLint p_WEye = -1;
  GLint base_color_linear = -1;
  GLint vertex_colors = -1;
  GLint opacity = -1;
  GLint unlit = -1;
  GLint metallic = -1;
  GLint roughness = -1;
  GLint light_count = -1;
  GLint l_W = -1;
  GLint light_radiance = -1;
  GLint ambient_sky_linear = -1;
  GLint ambient_ground_linear = -1;
  GLint env_floor_linear = -1;
  GLint shadow_enabled = -1;
  GLint shadow_map = -1;
  GLint T_SW = -1;
  GLint shadow_texel_mm = -1;
  GLint knit_pitch_mm = -1;
  GLint oit = -1;
  GLint view_dir_W = -1;
  GLint oit_depth_mm = -1;
};

// a program drawn as the full-screen triangle of background.vert
ShaderProgram FullScreenProgram(const std::string& name) {
  auto load = [](const std::string& path) {
    const char* text = FindEmbeddedShader(path);
    UNFURL_CHECK(text != nullptr);  // every shader is embedded at build time (shaders/CMakeLists.txt)
    return ShaderFile{path, text};
  };
  return ShaderProgram(load("shaders/common.glsl"), load("shaders/background.vert"),
                       load("shaders/" + name + ".frag"));
}

// a texture made to be rendered into and read with texelFetch: one level, nearest
GLuint RenderTexture(int w, int h, int samples, GLenum format) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  if (samples > 1) {
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
    glTexStorage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, format, w, h, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  } else {
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexStorage2D(GL_TEXTURE_2D, 1, format, w, h);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  return texture;
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options_;
  int samples_ = 1;  // what the colour buffer really has
  std::unique_ptr<GlContext> context_;

  GLuint msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;  // only when samples_ > 1
  GLuint final_fbo_ = 0, final_color_ = 0, final_depth_ = 0;
  GLuint shadow_fbo_ = 0, shadow_depth_ = 0;
  GLuint empty_vao_ = 0;
  // weighted blended OIT: accumulation and revealage at the colour buffer's sample count, drawn
  // with its depth buffer (test, no write)
  GLuint oit_fbo_ = 0, oit_accum_ = 0, oit_reveal_ = 0;
  // ambient occlusion: a single-sample copy of depth, the raw occlusion and its blur
  GLuint ao_depth_fbo_ = 0, ao_depth_ = 0;
  GLuint ao_raw_fbo_ = 0, ao_raw_ = 0;
  GLuint ao_fbo_ = 0, ao_ = 0;

  ShaderProgram background_;
  ShaderProgram mesh_;
  ShaderProgram shadow_;
  ShaderProgram ao_program_, ao_blur_program_, composite_program_;
  GLint bg_top_ = -1, bg_bottom_ = -1, bg_height_ = -1;
  GLint shadow_X_WM_ = -1, shadow_T_SW_ = -1;
  MeshUniforms mu_;

  std::unordered_map<const TriangleMesh*, GpuMesh> meshes_;
  std::unordered_map<const TriangleMesh*, MeshEdges> edges_;  // for feature lines, on first need
  ShaderProgram line_;
  GLint line_T_DW_ = -1, line_color_ = -1;
  std::vector<std::uint8_t> readback_;
  std::string description_;
  RenderTimes last_times_;
  int pack_invert_ = -1;  // GL_MESA_pack_invert: -1 not asked yet, 0 absent, 1 present

  void MakeCurrent() { context_->MakeCurrent(); }
  void CreateFramebuffers();
  void CreatePrograms();
  // the mesh's buffers, made on first sight; frame_only ones last until ReleaseFrameMeshes()
  const GpuMesh& Upload(const TriangleMesh& m, bool frame_only);
  // Fits the key light's orthographic shadow map to the draw list's bounding sphere.
  // Returns false when there is nothing to shadow.
  bool ShadowTransform(const DrawList& list, const Eigen::Vector3d& l_W, Eigen::Matrix4d* T_SW,
                       double* texel_mm);
  void DrawShadowMap(const DrawList& list, const Eigen::Matrix4d& T_SW);
  void DrawScene(const DrawList& list, bool shadowed, const Eigen::Matrix4d& T_SW, double texel_mm);
  // the view depth range (mm, along the camera's -z) of the translucent items' bounds, for the
  // OIT weight; false when there is no translucent item
  bool TranslucentDepthRange(const DrawList& list, const Eigen::Matrix4d& X_CW, float* near_mm,
                             float* far_mm) const;
  // the occlusion of the opaque depth now in the scene's framebuffer, blurred, into ao_
  void DrawAmbientOcclusion(const Camera& camera, const Eigen::Matrix4d& T_DC);
  // occlusion and translucent layers over the opaque colour, in the scene's framebuffer
  void Composite(bool oit, bool ao);
  // the feature lines of every opaque item, in world space, drawn over the opaque pass
  void DrawFeatureLines(const DrawList& list, const Eigen::Matrix4d& T_DW);
  void Delete(GpuMesh& gpu);
  void ReleaseFrameMeshes();
  void Release();
};

void Renderer::Impl::CreateFramebuffers() {
  const int w = options_.width;
  const int h = options_.height;
  // a size this context cannot hold is the user's to change, as a size beyond kMaxSize is
  GLint max_renderbuffer = 0, max_texture = 0, max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  const int max_side = std::min({max_renderbuffer, max_texture, max_viewport[0], max_viewport[1]});
  if (max_side > 0 && (w > max_side || h > max_side)) {
    throw InputError("--size " + std::to_string(w) + "x" + std::to_string(h) + ": this OpenGL context (" +
                     description_ + ") draws at most " + std::to_string(max_side) + " pixels a side");
  }
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int wanted = std::min(options_.msaa, std::max(max_samples, 1));
  // more samples than the context has: the most it has, said once
  if (wanted < options_.msaa) {
    Warn(SourceLoc{}, "msaa " + std::to_string(options_.msaa) + ": this OpenGL context supports at most " +
                          std::to_string(wanted) + " samples a pixel; drawing with " + std::to_string(wanted));
  }

  // bind, then edit (written when libOSMesa exported no direct-state-access entry points)
  auto check = [](GLuint fbo, const char* what) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw SystemError("OpenGL",
                        std::string(what) + " framebuffer incomplete (status " + Hex(status) + ")");
    }
  };
  auto make_renderbuffer = [w, h](GLuint* rb, int sample_count, GLenum format) {
    glGenRenderbuffers(1, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, *rb);
    if (sample_count > 1) {
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, sample_count, format, w, h);
    } else {
      glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    }
  };

  // the single-sample target: drawn into directly without MSAA, else the resolve destination
  make_renderbuffer(&final_color_, 1, GL_SRGB8_ALPHA8);
  glGenFramebuffers(1, &final_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, final_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, final_color_);
  if (wanted <= 1) {
    make_renderbuffer(&final_depth_, 1, GL_DEPTH_COMPONENT24);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, final_depth_);
  }
  check(final_fbo_, "colour");
  samples_ = 1;

  if (wanted > 1) {
    make_renderbuffer(&msaa_color_, wanted, GL_SRGB8_ALPHA8);
    GLint got = 1;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
    samples_ = std::max(got, 1);
    make_renderbuffer(&msaa_depth_, wanted, GL_DEPTH_COMPONENT24);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    check(msaa_fbo_, "multisampled");
  }

  // OIT targets sharing the scene's depth: RGBA16F sums (weights are at most 100 times an
  // opacity, so a few dozen layers stay far inside half floats) and R16F revealage (a product of
  // factors, so float: 8-bit unorm would round after each layer and depend on their order)
  oit_accum_ = RenderTexture(w, h, samples_, GL_RGBA16F);
  oit_reveal_ = RenderTexture(w, h, samples_, GL_R16F);
  const GLenum oit_target = samples_ > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  glGenFramebuffers(1, &oit_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, oit_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, oit_target, oit_accum_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, oit_target, oit_reveal_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            samples_ > 1 ? msaa_depth_ : final_depth_);
  const GLenum oit_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, oit_buffers);
  check(oit_fbo_, "transparency");

  // ambient occlusion: depth copied out of the scene's (one sample a pixel), then at half size
  // (a quarter of the pixels to shade: occlusion varies slowly) the raw (occlusion, view depth)
  // and the blurred occlusion, which the composite reads with bilinear filtering
  ao_depth_ = RenderTexture(w, h, 1, GL_DEPTH_COMPONENT24);
  glGenFramebuffers(1, &ao_depth_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, ao_depth_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, ao_depth_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check(ao_depth_fbo_, "occlusion depth");
  const int ao_w = (w + 1) / 2, ao_h = (h + 1) / 2;
  ao_raw_ = RenderTexture(ao_w, ao_h, 1, GL_RG32F);
  glGenFramebuffers(1, &ao_raw_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, ao_raw_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ao_raw_, 0);
  check(ao_raw_fbo_, "occlusion");
  ao_ = RenderTexture(ao_w, ao_h, 1, GL_R8);
  glBindTexture(GL_TEXTURE_2D, ao_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &ao_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, ao_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ao_, 0);
  check(ao_fbo_, "blurred occlusion");

  // the key light's depth map, sampled with hardware depth comparison (2x2 PCF per tap)
  glGenTextures(1, &shadow_depth_);
  glBindTexture(GL_TEXTURE_2D, shadow_depth_);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &shadow_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_depth_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check(shadow_fbo_, "shadow");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  // core profile draws need a bound vertex array, even the full-screen triangle's
  glGenVertexArrays(1, &empty_vao_);
  readback_.assign(static_cast<std::size_t>(w) * h * 4, 0);
}

void Renderer::Impl::CreatePrograms() {
  background_ = ShaderProgram::FromEmbedded("background");
  mesh_ = ShaderProgram::FromEmbedded("mesh");
  shadow_ = ShaderProgram::FromEmbedded("shadow");
  line_ = ShaderProgram::FromEmbedded("line");
  line_T_DW_ = line_.Uniform("u_T_DW");
  line_color_ = line_.Uniform("u_color_linear");
  bg_top_ = background_.Uniform("u_top_linear");
  bg_bottom_ = background_.Uniform("u_bottom_linear");
  bg_height_ = background_.Uniform("u_height_px");
  shadow_X_WM_ = shadow_.Uniform("u_X_WM");
  shadow_T_SW_ = shadow_.Uniform("u_T_SW");
  mu_.X_WM = mesh_.Uniform("u_X_WM");
  mu_.T_DW = mesh_.Uniform("u_T_DW");
  mu_.p_WEye = mesh_.Uniform("u_p_WEye");
  mu_.base_color_linear = mesh_.Uniform("u_base_color_linear");
  mu_.vertex_colors = mesh_.Uniform("u_vertex_colors");
  mu_.opacity = mesh_.Uniform("u_opacity");
  mu_.unlit = mesh_.Uniform("u_unlit");
  mu_.metallic = mesh_.Uniform("u_metallic");
  mu_.roughness = mesh_.Uniform("u_roughness");
  mu_.light_count = mesh_.Uniform("u_light_count");
  mu_.l_W = mesh_.Uniform("u_l_W");
  mu_.light_radiance = mesh_.Uniform("u_light_radiance");
  mu_.ambient_sky_linear = mesh_.Uniform("u_ambient_sky_linear");
  mu_.ambient_ground_linear = mesh_.Uniform("u_ambient_ground_linear");
  mu_.env_floor_linear = mesh_.Uniform("u_env_floor_linear");
  mu_.shadow_enabled = mesh_.Uniform("u_shadow_enabled");
  mu_.shadow_map = mesh_.Uniform("u_shadow_map");
  mu_.T_SW = mesh_.Uniform("u_T_SW");
  mu_.shadow_texel_mm = mesh_.Uniform("u_shadow_texel_mm");
  mu_.knit_pitch_mm = mesh_.Uniform("u_knit_pitch_mm");
  mu_.oit = mesh_.Uniform("u_oit");
  mu_.view_dir_W = mesh_.Uniform("u_view_dir_W");
  mu_.oit_depth_mm = mesh_.Uniform("u_oit_depth_mm");
  ao_program_ = FullScreenProgram("ao");
  ao_blur_program_ = FullScreenProgram("ao_blur");
  composite_program_ = FullScreenProgram("oit_composite");
  // samplers never change unit
  glUseProgram(ao_program_.id());
  glUniform1i(ao_program_.Uniform("u_depth"), static_cast<GLint>(kAoDepthUnit));
  glUseProgram(ao_blur_program_.id());
  glUniform1i(ao_blur_program_.Uniform("u_ao_depth"), static_cast<GLint>(kAoRawUnit));
  glUseProgram(composite_program_.id());
  glUniform1i(composite_program_.Uniform("u_accum_ms"), static_cast<GLint>(kAccumMsUnit));
  glUniform1i(composite_program_.Uniform("u_reveal_ms"), static_cast<GLint>(kRevealMsUnit));
  glUniform1i(composite_program_.Uniform("u_accum"), static_cast<GLint>(kAccumUnit));
  glUniform1i(composite_program_.Uniform("u_reveal"), static_cast<GLint>(kRevealUnit));
  glUniform1i(composite_program_.Uniform("u_ao_map"), static_cast<GLint>(kAoUnit));
  glUseProgram(0);
}

const GpuMesh& Renderer::Impl::Upload(const TriangleMesh& m, bool frame_only) {
  const auto found = meshes_.find(&m);
  if (found != meshes_.end()) return found->second;

  // a bad mesh would make llvmpipe read out of bounds: refuse it here, naming it
  const std::size_t n = m.positions_mm.size();
  if (m.normals.size() != n) {
    throw InputError("mesh '" + m.name + "': " + std::to_string(m.normals.size()) +
                     " normals for " + std::to_string(n) + " positions");
  }
  if (!m.colors_linear.empty() && m.colors_linear.size() != n) {
    throw InputError("mesh '" + m.name + "': " + std::to_string(m.colors_linear.size()) +
                     " colours for " + std::to_string(n) + " positions");
  }
  if (m.indices.size() % 3 != 0) {
    throw InputError("mesh '" + m.name + "': " + std::to_string(m.indices.size()) +
                     " indices is not a whole number of triangles");
  }
  for (const std::uint32_t i : m.indices) {
    if (i >= n) {
      throw InputError("mesh '" + m.name + "': index " + std::to_string(i) + " out of range (" +
                       std::to_string(n) + " vertices)");
    }
  }

  GpuMesh gpu;
  gpu.frame_only = frame_only;
  gpu.bounds_M = m.Bounds();
  gpu.index_count = static_cast<GLsizei>(m.indices.size());
  gpu.vertex_colors = !m.colors_linear.empty();
  if (gpu.index_count > 0) {
    // interleaved p_MV, n_M and, if the mesh has them, colours: six or nine floats a vertex,
    // every byte written
    const std::size_t stride = gpu.vertex_colors ? 9 : 6;
    std::vector<GLfloat> vertices(n * stride);
    for (std::size_t v = 0; v < n; ++v) {
      for (int k = 0; k < 3; ++k) {
        vertices[v * stride + static_cast<std::size_t>(k)] = m.positions_mm[v][k];
        vertices[v * stride + 3 + static_cast<std::size_t>(k)] = m.normals[v][k];
        if (gpu.vertex_colors) vertices[v * stride + 6 + static_cast<std::size_t>(k)] = m.colors_linear[v][k];
      }
    }
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferStorage(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GLfloat)),
                    vertices.data(), 0);
    glGenBuffers(1, &gpu.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);  // recorded in the vertex array
    glBufferStorage(GL_ELEMENT_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                    m.indices.data(), 0);
    glBindVertexBuffer(0, gpu.vbo, 0, static_cast<GLsizei>(stride * sizeof(GLfloat)));
    for (GLuint attribute = 0; attribute < (gpu.vertex_colors ? 3u : 2u); ++attribute) {
      glEnableVertexAttribArray(attribute);
      glVertexAttribFormat(attribute, 3, GL_FLOAT, GL_FALSE, attribute * 3 * sizeof(GLfloat));
      glVertexAttribBinding(attribute, 0);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
  return meshes_.emplace(&m, gpu).first->second;
}

bool Renderer::Impl::ShadowTransform(const DrawList& list, const Eigen::Vector3d& l_W,
                                     Eigen::Matrix4d* T_SW, double* texel_mm) {
  // bounding sphere of every drawn mesh's box corners in the world
  std::vector<Eigen::Vector3d> corners_W;
  corners_W.reserve(list.items.size() * 8);
  Eigen::AlignedBox3d box_W;
  for (const DrawItem& item : list.items) {
    if (item.mesh == nullptr) continue;
    const GpuMesh& gpu = meshes_.at(item.mesh);
    if (gpu.index_count == 0 || gpu.bounds_M.isEmpty()) continue;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p_MC =
          gpu.bounds_M.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)).cast<double>();
      const Eigen::Vector3d p_WC = item.X_WM * p_MC;
      corners_W.push_back(p_WC);
      box_W.extend(p_WC);
    }
  }
  if (corners_W.empty()) return false;
  const Eigen::Vector3d c_W = box_W.center();
  double radius = 0.0;
  for (const Eigen::Vector3d& p : corners_W) radius = std::max(radius, (p - c_W).norm());
  radius = std::max(radius, 1e-3);
  // a radius on a 2^(1/8) ladder and a centre on the texel grid keep the map's texels fixed
  // in the world while the scene moves a little, so shadow edges do not shimmer in animation
  radius = std::exp2(std::ceil(std::log2(radius * 1.02) * 8.0) / 8.0);
  const double texel = 2.0 * radius / kShadowMapSize;

  // light frame L: z toward the light, looking along -z like a camera
  const Eigen::Vector3d z_W = l_W.normalized();
  const Eigen::Vector3d helper_W =
      std::abs(z_W.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x_W = helper_W.cross(z_W).normalized();
  const Eigen::Vector3d y_W = z_W.cross(x_W);
  Eigen::Matrix3d R_LW;
  R_LW.row(0) = x_W.transpose();
  R_LW.row(1) = y_W.transpose();
  R_LW.row(2) = z_W.transpose();
  Eigen::Vector3d c_L = R_LW * c_W;
  c_L.x() = std::round(c_L.x() / texel) * texel;
  c_L.y() = std::round(c_L.y() / texel) * texel;
  Eigen::Matrix4d X_LW = Eigen::Matrix4d::Identity();
  X_LW.topLeftCorner<3, 3>() = R_LW;
  X_LW.topRightCorner<3, 1>() = -c_L;
  // orthographic: x, y and depth within +-radius of the centre; nearest the light is depth -1
  // (the margin of half a texel from snapping lies inside the 2 % added above)
  Eigen::Matrix4d T_SL = Eigen::Matrix4d::Identity();
  T_SL(0, 0) = 1.0 / radius;
  T_SL(1, 1) = 1.0 / radius;
  T_SL(2, 2) = -1.0 / radius;
  *T_SW = T_SL * X_LW;
  *texel_mm = texel;
  return true;
}

void Renderer::Impl::DrawShadowMap(const DrawList& list, const Eigen::Matrix4d& T_SW) {
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glViewport(0, 0, kShadowMapSize, kShadowMapSize);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  // slope-scaled offset against acne on faces lit at a grazing angle
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  glUseProgram(shadow_.id());
  const std::array<GLfloat, 16> T_SW_f = ToFloat(T_SW);
  glUniformMatrix4fv(shadow_T_SW_, 1, GL_FALSE, T_SW_f.data());
  for (const DrawItem& item : list.items) {
    if (item.mesh == nullptr || item.material.opacity < 1.0f) continue;
    const GpuMesh& gpu = meshes_.at(item.mesh);
    if (gpu.index_count == 0) continue;
    const std::array<GLfloat, 16> X_WM_f = ToFloat(item.X_WM.matrix());
    glUniformMatrix4fv(shadow_X_WM_, 1, GL_FALSE, X_WM_f.data());
    glBindVertexArray(gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::Impl::DrawScene(const DrawList& list, bool shadowed, const Eigen::Matrix4d& T_SW,
                               double texel_mm) {
  const int w = options_.width;
  const int h = options_.height;
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
  glViewport(0, 0, w, h);
  // shaders write linear light; the sRGB colour buffer encodes it per sample
  glEnable(GL_FRAMEBUFFER_SRGB);
  glDepthMask(GL_TRUE);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // background: a full-screen triangle, no depth
  glDisable(GL_DEPTH_TEST);
  glUseProgram(background_.id());
  glUniform3fv(bg_top_, 1, list.background_top_linear.data());
  glUniform3fv(bg_bottom_, 1, list.background_bottom_linear.data());
  glUniform1f(bg_height_, static_cast<GLfloat>(h));
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  if (list.items.empty()) return;

  // per-frame uniforms: camera composed in double, lights normalised
  const Eigen::Matrix4d X_CW = CameraFromWorld(list.camera);
  const Eigen::Matrix4d T_DC = ClipFromCamera(list.camera, static_cast<double>(w) / h);
  const Eigen::Matrix4d T_DW = T_DC * X_CW;
  std::array<GLfloat, 3 * kMaxLights> l_W{};
  std::array<GLfloat, 3 * kMaxLights> radiance{};
  int light_count = 0;
  // reflections see a floor of this albedo lit by the sky and the lights from above
  constexpr float kFloorAlbedo = 0.3f;
  Eigen::Vector3f env_floor = list.ambient_ground_linear + kFloorAlbedo * list.ambient_sky_linear;
  for (const DirectionalLight& light : list.lights) {
    const Eigen::Vector3f l = light.direction_W.normalized();
    const Eigen::Vector3f e = light.color_linear * light.intensity;
    env_floor += kFloorAlbedo * std::max(l.z(), 0.0f) * e;
    for (int k = 0; k < 3; ++k) {
      l_W[static_cast<std::size_t>(light_count * 3 + k)] = l[k];
      radiance[static_cast<std::size_t>(light_count * 3 + k)] = e[k];
    }
    ++light_count;
  }
  glUseProgram(mesh_.id());
  const std::array<GLfloat, 16> T_DW_f = ToFloat(T_DW);
  const std::array<GLfloat, 16> T_SW_f = ToFloat(T_SW);
  const Eigen::Vector3f p_WEye = list.camera.p_WEye.cast<float>();
  glUniformMatrix4fv(mu_.T_DW, 1, GL_FALSE, T_DW_f.data());
  glUniform3fv(mu_.p_WEye, 1, p_WEye.data());
  glUniform1i(mu_.light_count, light_count);
  glUniform3fv(mu_.l_W, kMaxLights, l_W.data());
  glUniform3fv(mu_.light_radiance, kMaxLights, radiance.data());
  glUniform3fv(mu_.ambient_sky_linear, 1, list.ambient_sky_linear.data());
  glUniform3fv(mu_.ambient_ground_linear, 1, list.ambient_ground_linear.data());
  glUniform3fv(mu_.env_floor_linear, 1, env_floor.data());
  glUniform1i(mu_.shadow_enabled, shadowed ? 1 : 0);
  glUniform1i(mu_.shadow_map, static_cast<GLint>(kShadowTextureUnit));
  glUniformMatrix4fv(mu_.T_SW, 1, GL_FALSE, T_SW_f.data());
  glUniform1f(mu_.shadow_texel_mm, static_cast<GLfloat>(texel_mm));
  const Eigen::Vector3f view_dir_W = -X_CW.block<1, 3>(2, 0).transpose().cast<float>();
  glUniform3fv(mu_.view_dir_W, 1, view_dir_W.data());
  float oit_near_mm = 0.0f, oit_far_mm = 0.0f;
  const bool oit = TranslucentDepthRange(list, X_CW, &oit_near_mm, &oit_far_mm);
  const GLfloat oit_depth_mm[2] = {oit_near_mm, oit_far_mm};
  glUniform2fv(mu_.oit_depth_mm, 1, oit_depth_mm);
  glUniform1i(mu_.oit, 0);
  glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_depth_);

  // opaque meshes in list order; both faces drawn, since parts may be open shells
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  auto draw_items = [&](bool translucent) {
    for (const DrawItem& item : list.items) {
      if (item.mesh == nullptr || (item.material.opacity < 1.0f) != translucent) continue;
      const GpuMesh& gpu = meshes_.at(item.mesh);
      if (gpu.index_count == 0) continue;
      const std::array<GLfloat, 16> X_WM_f = ToFloat(item.X_WM.matrix());
      glUniformMatrix4fv(mu_.X_WM, 1, GL_FALSE, X_WM_f.data());
      glUniform3fv(mu_.base_color_linear, 1, item.material.base_color_linear.data());
      glUniform1i(mu_.vertex_colors, gpu.vertex_colors ? 1 : 0);
      glUniform1i(mu_.unlit, item.material.unlit ? 1 : 0);
      glUniform1f(mu_.opacity, translucent ? std::max(item.material.opacity, 0.0f) : 1.0f);
      glUniform1f(mu_.metallic, item.material.metallic);
      glUniform1f(mu_.roughness, item.material.roughness);
      glUniform1f(mu_.knit_pitch_mm, translucent ? std::max(item.material.knit_pitch_mm, 0.0f) : 0.0f);
      glBindVertexArray(gpu.vao);
      glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    }
  };
  // with feature lines the opaque faces sit a little behind their edges' lines
  if (list.feature_lines) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
  }
  draw_items(false);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (list.feature_lines) DrawFeatureLines(list, T_DW);

  // the translucent ones in any order (weighted blended OIT): weighted premultiplied colour
  // summed into the accumulation, revealage multiplied by (1 - opacity), against the opaque depth
  // without writing it. They are composited after the occlusion, which sees opaque depth only.
  if (oit) {
    glBindFramebuffer(GL_FRAMEBUFFER, oit_fbo_);
    const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_COLOR, 1, one);
    glUseProgram(mesh_.id());
    glUniform1i(mu_.oit, 1);
    glEnable(GL_BLEND);
    glBlendFunci(0, GL_ONE, GL_ONE);
    glBlendFunci(1, GL_ZERO, GL_ONE_MINUS_SRC_COLOR);
    glDepthMask(GL_FALSE);
    draw_items(true);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
  }
  if (list.ambient_occlusion) DrawAmbientOcclusion(list.camera, T_DC);
  if (oit || list.ambient_occlusion) Composite(oit, list.ambient_occlusion);
  glBindVertexArray(0);
}

bool Renderer::Impl::TranslucentDepthRange(const DrawList& list, const Eigen::Matrix4d& X_CW,
                                           float* near_mm, float* far_mm) const {
  double z_min = std::numeric_limits<double>::infinity();
  double z_max = -z_min;
  for (const DrawItem& item : list.items) {
    if (item.mesh == nullptr || !(item.material.opacity < 1.0f)) continue;
    const GpuMesh& gpu = meshes_.at(item.mesh);
    if (gpu.index_count == 0 || gpu.bounds_M.isEmpty()) continue;
    const Eigen::Matrix4d X_CM = X_CW * item.X_WM.matrix();
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p_M =
          gpu.bounds_M.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)).cast<double>();
      const double z = -(X_CM.block<1, 3>(2, 0).dot(p_M) + X_CM(2, 3));  // view depth
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
    }
  }
  if (!(z_min <= z_max)) return false;
  *near_mm = static_cast<float>(z_min);
  *far_mm = static_cast<float>(z_max);
  return true;
}

void Renderer::Impl::DrawAmbientOcclusion(const Camera& camera, const Eigen::Matrix4d& T_DC) {
  const int w = options_.width;
  const int h = options_.height;
  // one depth sample a pixel (the blit takes one of the samples, not an average)
  glBindFramebuffer(GL_READ_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ao_depth_fbo_);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(empty_vao_);

  // occlusion at half size: the camera frame from the depth, the disc's radius in pixels from
  // the projection
  const int ao_w = (w + 1) / 2, ao_h = (h + 1) / 2;
  glViewport(0, 0, ao_w, ao_h);
  glBindFramebuffer(GL_FRAMEBUFFER, ao_raw_fbo_);
  glUseProgram(ao_program_.id());
  glUniform4f(ao_program_.Uniform("u_projection"), static_cast<GLfloat>(T_DC(0, 0)),
              static_cast<GLfloat>(T_DC(1, 1)), static_cast<GLfloat>(T_DC(2, 2)), static_cast<GLfloat>(T_DC(2, 3)));
  glUniform2f(ao_program_.Uniform("u_size_px"), static_cast<GLfloat>(ao_w), static_cast<GLfloat>(ao_h));
  glUniform1f(ao_program_.Uniform("u_radius_mm"), kAoRadiusMm);
  // T_DC(1, 1) is the NDC y per mm at depth 1 (perspective) or per mm (orthographic)
  glUniform1f(ao_program_.Uniform("u_px_per_mm"), static_cast<GLfloat>(0.5 * ao_h * T_DC(1, 1)));
  glUniform1i(ao_program_.Uniform("u_orthographic"), camera.orthographic ? 1 : 0);
  glUniform1f(ao_program_.Uniform("u_strength"), kAoStrength);
  glActiveTexture(GL_TEXTURE0 + kAoDepthUnit);
  glBindTexture(GL_TEXTURE_2D, ao_depth_);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  // the 4x4 depth-aware blur
  glBindFramebuffer(GL_FRAMEBUFFER, ao_fbo_);
  glUseProgram(ao_blur_program_.id());
  glUniform1f(ao_blur_program_.Uniform("u_tolerance_mm"), kAoBlurToleranceMm);
  glActiveTexture(GL_TEXTURE0 + kAoRawUnit);
  glBindTexture(GL_TEXTURE_2D, ao_raw_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glViewport(0, 0, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
}

void Renderer::Impl::Composite(bool oit, bool ao) {
  // once a pixel, blended into every sample (see shaders/oit_composite.frag)
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_BLEND);
  // colour = src + dst * src.a; the frame's alpha stays 1
  glBlendFuncSeparate(GL_ONE, GL_SRC_ALPHA, GL_ZERO, GL_ONE);
  glUseProgram(composite_program_.id());
  glUniform1i(composite_program_.Uniform("u_oit"), oit ? 1 : 0);
  glUniform1i(composite_program_.Uniform("u_multisampled"), samples_ > 1 ? 1 : 0);
  glUniform1i(composite_program_.Uniform("u_samples"), samples_);
  glUniform1i(composite_program_.Uniform("u_ao"), ao ? 1 : 0);
  if (samples_ > 1) {
    glActiveTexture(GL_TEXTURE0 + kAccumMsUnit);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, oit_accum_);
    glActiveTexture(GL_TEXTURE0 + kRevealMsUnit);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, oit_reveal_);
  } else {
    glActiveTexture(GL_TEXTURE0 + kAccumUnit);
    glBindTexture(GL_TEXTURE_2D, oit_accum_);
    glActiveTexture(GL_TEXTURE0 + kRevealUnit);
    glBindTexture(GL_TEXTURE_2D, oit_reveal_);
  }
  glActiveTexture(GL_TEXTURE0 + kAoUnit);
  glBindTexture(GL_TEXTURE_2D, ao_);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  glEnable(GL_MULTISAMPLE);
  glEnable(GL_DEPTH_TEST);
  glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
}

void Renderer::Impl::DrawFeatureLines(const DrawList& list, const Eigen::Matrix4d& T_DW) {
  // segments in world space: creases and open edges always, smooth edges where the faces on them
  // turn from the eye to away from it (the eye's position in the mesh's frame decides)
  std::vector<GLfloat> vertices;
  std::vector<const TriangleMesh*> fresh;  // frame meshes whose edges this frame has found
  for (const DrawItem& item : list.items) {
    if (item.mesh == nullptr || item.material.opacity < 1.0f || item.mesh->indices.empty()) continue;
    auto found = edges_.find(item.mesh);
    const bool stale = item.frame_mesh != nullptr && std::find(fresh.begin(), fresh.end(), item.mesh) == fresh.end();
    if (found == edges_.end() || stale) {
      found = edges_.insert_or_assign(item.mesh, FindEdges(*item.mesh)).first;
      if (item.frame_mesh != nullptr) fresh.push_back(item.mesh);
    }
    const Eigen::Vector3f p_MEye = (item.X_WM.inverse() * list.camera.p_WEye).cast<float>();
    for (const MeshEdges::Edge& e : found->second.edges) {
      bool draw = e.always;
      if (!draw) {
        const Eigen::Vector3f to_eye = p_MEye - e.a;
        draw = (e.n1.dot(to_eye) > 0) != (e.n2.dot(to_eye) > 0);
      }
      if (!draw) continue;
      for (const Eigen::Vector3f& p_M : {e.a, e.b}) {
        const Eigen::Vector3d p_W = item.X_WM * p_M.cast<double>();
        vertices.insert(vertices.end(), {static_cast<GLfloat>(p_W.x()), static_cast<GLfloat>(p_W.y()),
                                         static_cast<GLfloat>(p_W.z())});
      }
    }
  }
  // a frame's own meshes change every frame: their edges are not kept
  for (const DrawItem& item : list.items) {
    if (item.frame_mesh != nullptr) edges_.erase(item.mesh);
  }
  if (vertices.empty()) return;
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferStorage(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GLfloat)), vertices.data(), 0);
  glBindVertexBuffer(0, vbo, 0, 3 * sizeof(GLfloat));
  glEnableVertexAttribArray(0);
  glVertexAttribFormat(0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexAttribBinding(0, 0);
  glUseProgram(line_.id());
  const std::array<GLfloat, 16> T_DW_f = ToFloat(T_DW);
  glUniformMatrix4fv(line_T_DW_, 1, GL_FALSE, T_DW_f.data());
  const GLfloat ink[3] = {0.012f, 0.013f, 0.015f};  // near black in linear light
  glUniform3fv(line_color_, 1, ink);
  glDepthFunc(GL_LEQUAL);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size() / 3));
  glDepthFunc(GL_LESS);
  glBindVertexArray(0);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
}

void Renderer::Impl::Delete(GpuMesh& gpu) {
  glDeleteVertexArrays(1, &gpu.vao);
  glDeleteBuffers(1, &gpu.vbo);
  glDeleteBuffers(1, &gpu.ibo);
}

void Renderer::Impl::ReleaseFrameMeshes() {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if (it->second.frame_only) {
      Delete(it->second);
      it = meshes_.erase(it);
    } else {
      ++it;
    }
  }
}

void Renderer::Impl::Release() {
  for (auto& entry : meshes_) Delete(entry.second);
  meshes_.clear();
  edges_.clear();
  background_ = ShaderProgram();
  mesh_ = ShaderProgram();
  shadow_ = ShaderProgram();
  line_ = ShaderProgram();
  ao_program_ = ShaderProgram();
  ao_blur_program_ = ShaderProgram();
  composite_program_ = ShaderProgram();
  const GLuint framebuffers[] = {msaa_fbo_, final_fbo_, shadow_fbo_, oit_fbo_, ao_depth_fbo_, ao_raw_fbo_, ao_fbo_};
  glDeleteFramebuffers(7, framebuffers);
  const GLuint renderbuffers[] = {msaa_color_, msaa_depth_, final_color_, final_depth_};
  glDeleteRenderbuffers(4, renderbuffers);
  const GLuint textures[] = {shadow_depth_, oit_accum_, oit_reveal_, ao_depth_, ao_raw_, ao_};
  glDeleteTextures(6, textures);
  glDeleteVertexArrays(1, &empty_vao_);
}

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  if (options.width < kMinSize || options.width > kMaxSize || options.height < kMinSize ||
      options.height > kMaxSize) {
    throw InputError("--size " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ": width and height must be within " +
                     std::to_string(kMinSize) + ".." + std::to_string(kMaxSize));
  }
  if (options.msaa < 1 || options.msaa > kMaxMsaa) {
    throw InputError("--msaa " + std::to_string(options.msaa) + ": must be within 1.." +
                     std::to_string(kMaxMsaa));
  }
  TuneMallocOnce();
  impl_->options_ = options;

  impl_->context_ = GlContext::Create(options.backend);
  try {
    impl_->MakeCurrent();
    impl_->description_ = impl_->context_->Description();
    impl_->CreateFramebuffers();
    impl_->CreatePrograms();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  } catch (...) {
    impl_->Release();
    throw;
  }
}

Renderer::~Renderer() {
  if (impl_->context_ == nullptr) return;
  try {
    impl_->MakeCurrent();
    impl_->Release();
  } catch (const SystemError&) {
    // a context that cannot be made current any more takes its objects with it
  }
}

Image Renderer::Render(const DrawList& list) {
  Image image;
  Render(list, &image);
  return image;
}

void Renderer::Render(const DrawList& list, Image* image) {
  const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  Impl& im = *impl_;
  im.MakeCurrent();
  // the lights are the caller's (animate's studio lights from a checked camera), never a scene's
  // values: a bad one is a bug
  UNFURL_CHECK(static_cast<int>(list.lights.size()) <= kMaxLights);
  for (const DirectionalLight& light : list.lights) UNFURL_CHECK(light.direction_W.norm() > 1e-12f);
  // this frame's own meshes go when it is done, however it ends
  struct FrameMeshes {
    Impl& im;
    ~FrameMeshes() { im.ReleaseFrameMeshes(); }
  } frame_meshes{im};
  for (const DrawItem& item : list.items) {
    if (item.mesh != nullptr) im.Upload(*item.mesh, item.frame_mesh != nullptr);
  }

  // the key light's shadow map first: it is sampled by the scene pass
  Eigen::Matrix4d T_SW = Eigen::Matrix4d::Identity();
  double texel_mm = 0.0;
  bool shadowed = false;
  if (!list.lights.empty()) {
    shadowed =
        im.ShadowTransform(list, list.lights[0].direction_W.cast<double>(), &T_SW, &texel_mm);
  }
  if (shadowed) im.DrawShadowMap(list, T_SW);
  im.DrawScene(list, shadowed, T_SW, texel_mm);

  // resolve: with GL_FRAMEBUFFER_SRGB on, samples are averaged in linear light, then encoded
  const int w = im.options_.width;
  const int h = im.options_.height;
  if (im.samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, im.msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, im.final_fbo_);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  // read the stored sRGB bytes as they are (no decode on the way out); the draw is timed to its
  // end (glFinish changes no pixel), the read-back from there
  glFinish();
  const std::chrono::steady_clock::time_point drawn = std::chrono::steady_clock::now();
  glDisable(GL_FRAMEBUFFER_SRGB);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, im.final_fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  if (image->width != w || image->height != h || image->rgba.size() != static_cast<std::size_t>(w) * h * 4) {
    *image = Image(w, h);
  }
  // GL rows run bottom to top, Image rows top to bottom: Mesa's pack-invert extension reads them
  // in that order straight into the Image, which spares a copy and a flip of the whole frame;
  // without it, read into readback_ and flip row by row
  if (im.pack_invert_ < 0) {
    im.pack_invert_ = 0;
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
      const char* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
      if (name != nullptr && std::string(name) == "GL_MESA_pack_invert") im.pack_invert_ = 1;
    }
  }
  if (im.pack_invert_ == 1) {
    glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image->rgba.data());
    glPixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
  } else {
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, im.readback_.data());
  }
  GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    std::string codes = Hex(error);
    while ((error = glGetError()) != GL_NO_ERROR) codes += ", " + Hex(error);
    throw SystemError("OpenGL", "error " + codes + " while rendering a frame");
  }
  if (im.pack_invert_ != 1) {
    const std::size_t row_bytes = static_cast<std::size_t>(w) * 4;
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* from = im.readback_.data() + static_cast<std::size_t>(h - 1 - y) * row_bytes;
      std::copy(from, from + row_bytes, image->rgba.data() + static_cast<std::size_t>(y) * row_bytes);
    }
  }
  const std::chrono::steady_clock::time_point read = std::chrono::steady_clock::now();
  im.last_times_.draw_s = std::chrono::duration<double>(drawn - start).count();
  im.last_times_.read_back_s = std::chrono::duration<double>(read - drawn).count();
}

RenderTimes Renderer::LastFrameTimes() const { return impl_->last_times_; }

std::string Renderer::Description() const { return impl_->description_; }

int Renderer::Samples() const { return impl_->samples_; }

}  // namespace unfurl
