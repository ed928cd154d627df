// The renderer: a shadow pass for the key light; the background gradient into a multisampled sRGB
// framebuffer; the opaque meshes' surfaces (normal and material, packed) at every sample, then
// screen-space ambient occlusion from their depth and one full-screen deferred pass that shades
// each pixel once (each sample where its samples differ); feature lines; the translucent meshes
// shaded forward into weighted blended OIT and composited; the samples resolved, FXAA when asked,
// and the picture read back top to bottom. Closed parts are drawn with back faces culled.
// llvmpipe (the target) runs both sides of a branch that varies across a block of pixels, so the
// shaders put optional work in loops, which it leaves early, and full-screen passes are scissored
// to where the items can be.
#include "render/renderer.h"

#include <malloc.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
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
#include "render/cull_order.h"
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
// the deferred pass's surface and depth, and the FXAA pass's picture
constexpr GLuint kSurfaceUnit = 8, kDepthUnit = 9, kFxaaUnit = 10;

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
  std::uint64_t identity = 0;  // the TriangleMesh's, whose address keys it (MeshIdentity)
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  GLsizei index_count = 0;
  // the index buffer's triangles in OrderForCulling's order: closed parts wound outward, then
  // inward, then the rest (a frame's own mesh: all the rest)
  GLsizei outward_count = 0, inward_count = 0;
  Eigen::AlignedBox3f bounds_M;  // empty for an empty mesh
  bool frame_only = false;       // a DrawItem::frame_mesh: deleted when the frame is done
  bool vertex_colors = false;    // the buffer holds a colour per vertex
};

// Draws an opaque mesh (its vertex array bound): its closed parts with the faces turned away from
// the eye culled (they are hidden behind the near side), the rest whole. Only for opaque draws:
// through a translucent shell its far side shows.
void DrawCulled(const GpuMesh& gpu) {
  GLsizei first = 0;
  auto draw = [&first](GLsizei count) {
    if (count <= 0) return;
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t)));
    first += count;
  };
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  draw(gpu.outward_count);
  glCullFace(GL_FRONT);  // inside-out shells: their back faces are the ones seen
  draw(gpu.inward_count);
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  draw(gpu.index_count - gpu.outward_count - gpu.inward_count);
}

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

// Which corners and faces a mesh's edges join: what FindEdges searches for (corners joined by
// exact position, the faces on each edge), kept apart from the positions so that a frame's own
// mesh, rebuilt every frame with the same triangles (a rope, the gores coloured by deviation),
// is searched once.
struct EdgeTopology {
  struct Edge {
    std::uint32_t a = 0, b = 0;           // a vertex at each end
    std::int64_t face1 = -1, face2 = -1;  // the faces on it; face2 -1 unless exactly two
    bool shared_by_more = false;          // more than two faces: always drawn
  };
  std::vector<Edge> edges;
};

EdgeTopology FindEdgeTopology(const TriangleMesh& m) {
  // corners joined by exact position, then each edge's faces
  std::map<std::array<float, 3>, std::uint32_t> id_of;
  std::vector<std::uint32_t> id(m.positions_mm.size());
  std::vector<std::uint32_t> vertex_of;  // a vertex for each joined corner
  for (std::size_t v = 0; v < m.positions_mm.size(); ++v) {
    const Eigen::Vector3f& p = m.positions_mm[v];
    const auto [at, added] = id_of.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(id_of.size()));
    if (added) vertex_of.push_back(static_cast<std::uint32_t>(v));
    id[v] = at->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> faces_of;
  for (std::size_t t = 0; t < m.indices.size() / 3; ++t) {
    const std::uint32_t i[3] = {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
    const Eigen::Vector3f n = (m.positions_mm[i[1]] - m.positions_mm[i[0]]).cross(m.positions_mm[i[2]] - m.positions_mm[i[0]]);
    if (n.norm() < 1e-12f) continue;  // a degenerate face has no side
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = id[i[k]], b = id[i[(k + 1) % 3]];
      faces_of[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  }
  EdgeTopology out;
  out.edges.reserve(faces_of.size());
  for (const auto& [key, faces] : faces_of) {
    EdgeTopology::Edge e;
    e.a = vertex_of[key.first];
    e.b = vertex_of[key.second];
    e.face1 = static_cast<std::int64_t>(faces[0]);
    if (faces.size() == 2) e.face2 = static_cast<std::int64_t>(faces[1]);
    e.shared_by_more = faces.size() > 2;
    out.edges.push_back(e);
  }
  return out;
}

// the edges of `m` as it is now, on the joins `topology` found (FindEdgeTopology of a mesh with
// the same triangles)
MeshEdges EdgesOf(const TriangleMesh& m, const EdgeTopology& topology) {
  auto face_normal = [&m](std::int64_t t) {
    const std::size_t k = static_cast<std::size_t>(3 * t);
    const Eigen::Vector3f& p0 = m.positions_mm[m.indices[k]];
    const Eigen::Vector3f n = (m.positions_mm[m.indices[k + 1]] - p0).cross(m.positions_mm[m.indices[k + 2]] - p0);
    return n.norm() < 1e-12f ? Eigen::Vector3f::Zero().eval() : n.normalized().eval();
  };
  const float cos_crease = static_cast<float>(std::cos(kCreaseDeg * M_PI / 180.0));
  MeshEdges out;
  out.edges.reserve(topology.edges.size());
  for (const EdgeTopology::Edge& t : topology.edges) {
    MeshEdges::Edge e;
    e.a = m.positions_mm[t.a];
    e.b = m.positions_mm[t.b];
    e.n1 = face_normal(t.face1);
    e.n2 = t.face2 >= 0 ? face_normal(t.face2) : Eigen::Vector3f::Zero();
    e.always = t.shared_by_more || t.face2 < 0 || e.n1.dot(e.n2) < cos_crease;
    out.edges.push_back(e);
  }
  return out;
}

MeshEdges FindEdges(const TriangleMesh& m) { return EdgesOf(m, FindEdgeTopology(m)); }

// what identifies a frame mesh's topology from frame to frame: its vertex count and triangles
std::uint64_t TopologyKey(const TriangleMesh& m) {
  std::uint64_t h = 1469598103934665603ull ^ m.positions_mm.size();
  for (const std::uint32_t i : m.indices) h = (h ^ i) * 1099511628211ull;
  return (h ^ m.indices.size()) * 1099511628211ull;
}

// shaders/lighting.glsl's uniforms, in each program that includes it
struct LightingUniforms {
  GLint p_WEye = -1;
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
  void Find(const ShaderProgram& program) {
    p_WEye = program.Uniform("u_p_WEye");
    light_count = program.Uniform("u_light_count");
    l_W = program.Uniform("u_l_W");
    light_radiance = program.Uniform("u_light_radiance");
    ambient_sky_linear = program.Uniform("u_ambient_sky_linear");
    ambient_ground_linear = program.Uniform("u_ambient_ground_linear");
    env_floor_linear = program.Uniform("u_env_floor_linear");
    shadow_enabled = program.Uniform("u_shadow_enabled");
    shadow_map = program.Uniform("u_shadow_map");
    T_SW = program.Uniform("u_T_SW");
    shadow_texel_mm = program.Uniform("u_shadow_texel_mm");
  }
};

// a mesh program's per-item and per-frame uniforms (shaders/mesh.* and shaders/gbuffer.*; a
// uniform a program lacks is -1, which GL ignores)
struct MeshUniforms {
  GLint X_WM = -1;
  GLint T_DW = -1;
  GLint base_color_linear = -1;
  GLint vertex_colors = -1;
  GLint opacity = -1;
  GLint unlit = -1;
  GLint metallic = -1;
  GLint roughness = -1;
  GLint knit_pitch_mm = -1;
  GLint oit = -1;
  GLint view_dir_W = -1;
  GLint oit_depth_mm = -1;
  void Find(const ShaderProgram& program) {
    X_WM = program.Uniform("u_X_WM");
    T_DW = program.Uniform("u_T_DW");
    base_color_linear = program.Uniform("u_base_color_linear");
    vertex_colors = program.Uniform("u_vertex_colors");
    opacity = program.Uniform("u_opacity");
    unlit = program.Uniform("u_unlit");
    metallic = program.Uniform("u_metallic");
    roughness = program.Uniform("u_roughness");
    knit_pitch_mm = program.Uniform("u_knit_pitch_mm");
    oit = program.Uniform("u_oit");
    view_dir_W = program.Uniform("u_view_dir_W");
    oit_depth_mm = program.Uniform("u_oit_depth_mm");
  }
};

// shaders/deferred.frag's own uniforms
struct DeferredUniforms {
  GLint samples = -1, projection = -1, orthographic = -1, R_WC = -1, size_px = -1;
  GLint top_linear = -1, bottom_linear = -1, ao = -1, sample_xy = -1, mm_per_px = -1;
  void Find(const ShaderProgram& program) {
    mm_per_px = program.Uniform("u_mm_per_px");
    sample_xy = program.Uniform("u_sample_xy");
    samples = program.Uniform("u_samples");
    projection = program.Uniform("u_projection");
    orthographic = program.Uniform("u_orthographic");
    R_WC = program.Uniform("u_R_WC");
    size_px = program.Uniform("u_size_px");
    top_linear = program.Uniform("u_top_linear");
    bottom_linear = program.Uniform("u_bottom_linear");
    ao = program.Uniform("u_ao");
  }
};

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

// The frame's passes on two clocks: the calling thread's and the GL timeline's (a timestamp
// query where each pass starts, and one where the frame's drawing ends). Read after glFinish, when
// every query's result is there, so reading them never waits.
class PassClock {
 public:
  static constexpr int kMaxPasses = 15;
  void Create() { glGenQueries(kMaxPasses + 1, queries_.data()); }
  void Delete() {
    if (queries_[0] != 0) glDeleteQueries(kMaxPasses + 1, queries_.data());
    queries_.fill(0);
  }
  void Start() { count_ = 0; }
  // the pass `name` (a string literal) starts here; the one before it ends
  void Mark(const char* name) {
    UNFURL_CHECK(count_ < kMaxPasses);  // the renderer names at most kMaxPasses passes a frame
    Stamp();
    names_[static_cast<std::size_t>(count_++)] = name;
  }
  // the frame's drawing ends here (call before glFinish); then Read() after it
  void Stop() { Stamp(); }
  void Read(std::vector<PassTime>* passes) const {
    passes->clear();
    std::array<GLuint64, kMaxPasses + 1> gl_ns{};
    for (int i = 0; i <= count_; ++i) {
      glGetQueryObjectui64v(queries_[static_cast<std::size_t>(i)], GL_QUERY_RESULT, &gl_ns[static_cast<std::size_t>(i)]);
    }
    for (int i = 0; i < count_; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      PassTime pass;
      pass.name = names_[k];
      pass.cpu_s = std::chrono::duration<double>(cpu_[k + 1] - cpu_[k]).count();
      // a timeline that stamps out of order (never seen) reads as zero, not as years
      pass.gl_s = gl_ns[k + 1] > gl_ns[k] ? 1e-9 * static_cast<double>(gl_ns[k + 1] - gl_ns[k]) : 0.0;
      passes->push_back(pass);
    }
  }

 private:
  void Stamp() {
    const std::size_t k = static_cast<std::size_t>(count_);
    glQueryCounter(queries_[k], GL_TIMESTAMP);
    cpu_[k] = std::chrono::steady_clock::now();
  }
  std::array<GLuint, kMaxPasses + 1> queries_{};
  std::array<const char*, kMaxPasses> names_{};
  std::array<std::chrono::steady_clock::time_point, kMaxPasses + 1> cpu_{};
  int count_ = 0;
};

}  // namespace

struct Renderer::Impl {
  RenderOptions options_;
  int samples_ = 1;  // what the colour buffer really has
  std::unique_ptr<GlContext> context_;

  // the scene's colour and depth: msaa_* when samples_ > 1, else final_*; the depth is a texture,
  // read by the deferred pass
  GLuint msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;  // only when samples_ > 1
  GLuint final_fbo_ = 0, final_color_ = 0, final_depth_ = 0;  // final_color_ a texture
  // --fxaa: final_color_'s bytes as they are stored (an RGBA8 view: no sRGB decode), read by the
  // FXAA pass into fxaa_color_, which is then read back
  GLuint final_bytes_ = 0, fxaa_fbo_ = 0, fxaa_color_ = 0;
  // the opaque items' surfaces (shaders/gbuffer.frag) at the scene's samples, with its depth: one
  // 64-bit texel a sample, a RGBA16UI view of the OIT accumulation's storage (dead once the opaque
  // items are shaded; the translucent pass clears it first), so it costs no memory. And the
  // scene's colour alone, which the deferred pass draws into while it reads that depth.
  GLuint gbuffer_fbo_ = 0, gbuffer_surface_ = 0;
  GLuint shade_fbo_ = 0;
  GLuint shadow_fbo_ = 0, shadow_depth_ = 0;
  GLuint empty_vao_ = 0;
  // weighted blended OIT: accumulation and revealage at the colour buffer's sample count, drawn
  // with its depth buffer (test, no write)
  GLuint oit_fbo_ = 0, oit_accum_ = 0, oit_reveal_ = 0;
  // ambient occlusion at half size, from the scene's depth: the raw occlusion and its blur
  GLuint ao_raw_fbo_ = 0, ao_raw_ = 0;
  GLuint ao_fbo_ = 0, ao_ = 0;

  ShaderProgram background_;
  ShaderProgram mesh_;      // the translucent items, forward
  ShaderProgram gbuffer_;   // the opaque items' surfaces
  ShaderProgram deferred_;  // and their shading
  ShaderProgram shadow_;
  ShaderProgram ao_program_, ao_blur_program_, composite_program_, fxaa_;
  GLint bg_top_ = -1, bg_bottom_ = -1, bg_height_ = -1;
  GLint shadow_X_WM_ = -1, shadow_T_SW_ = -1;
  MeshUniforms mu_, gu_;  // mesh_'s and gbuffer_'s
  LightingUniforms mesh_lights_, deferred_lights_;
  DeferredUniforms du_;

  std::unordered_map<const TriangleMesh*, GpuMesh> meshes_;
  std::unordered_map<const TriangleMesh*, MeshEdges> edges_;  // for feature lines, on first need
  // frame meshes' edge topologies by TopologyKey (a few: the scene's ropes, the gores)
  std::unordered_map<std::uint64_t, EdgeTopology> frame_topologies_;
  static constexpr std::size_t kMaxFrameTopologies = 64;
  ShaderProgram line_;
  GLint line_T_DW_ = -1, line_color_ = -1;
  std::vector<std::uint8_t> readback_;
  std::string description_;
  RenderTimes last_times_;
  int pack_invert_ = -1;  // GL_MESA_pack_invert: -1 not asked yet, 0 absent, 1 present
  PassClock clock_;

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
  // the opaque items shaded from their surfaces, into the scene's colour (see shaders/deferred.frag)
  void DrawDeferred(const DrawList& list, const Eigen::Matrix4d& X_CW, const Eigen::Matrix4d& T_DC,
                    const std::array<int, 4>& box);
  // the window rectangle (x, y, width, height; y up) that holds every opaque item's bounds, or
  // the whole picture when one reaches behind the eye; empty when there is none
  std::array<int, 4> OpaqueWindowBox(const DrawList& list, const Eigen::Matrix4d& T_DW) const;
  // the view depth range (mm, along the camera's -z) of the translucent items' bounds, for the
  // OIT weight; false when there is no translucent item
  bool TranslucentDepthRange(const DrawList& list, const Eigen::Matrix4d& X_CW, float* near_mm,
                             float* far_mm) const;
  // the occlusion of the opaque depth now in the scene's framebuffer, blurred, into ao_
  // (only within `box`, the opaque items' window box: see OpaqueWindowBox)
  void DrawAmbientOcclusion(const Camera& camera, const Eigen::Matrix4d& T_DC, const std::array<int, 4>& box);
  // the translucent layers over the opaque colour, in the scene's framebuffer
  void Composite();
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
  final_color_ = RenderTexture(w, h, 1, GL_SRGB8_ALPHA8);
  glGenFramebuffers(1, &final_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, final_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, final_color_, 0);
  if (wanted <= 1) {
    final_depth_ = RenderTexture(w, h, 1, GL_DEPTH_COMPONENT24);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, final_depth_, 0);
  }
  check(final_fbo_, "colour");
  samples_ = 1;

  if (wanted > 1) {
    make_renderbuffer(&msaa_color_, wanted, GL_SRGB8_ALPHA8);
    GLint got = 1;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
    samples_ = std::max(got, 1);
    msaa_depth_ = RenderTexture(w, h, samples_, GL_DEPTH_COMPONENT24);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, msaa_depth_, 0);
    check(msaa_fbo_, "multisampled");
  }
  const GLenum scene_target = samples_ > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  const GLuint scene_depth = samples_ > 1 ? msaa_depth_ : final_depth_;
  const GLuint scene_color = samples_ > 1 ? msaa_color_ : final_color_;

  // the opaque surfaces, packed (shaders/surface.glsl), drawn with the scene's depth; the deferred
  // pass shades them into the scene's colour alone
  glGenFramebuffers(1, &gbuffer_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_fbo_);
  oit_accum_ = RenderTexture(w, h, samples_, GL_RGBA16F);
  glGenTextures(1, &gbuffer_surface_);
  glTextureView(gbuffer_surface_, scene_target, oit_accum_, GL_RGBA16UI, 0, 1, 0, 1);
  if (samples_ <= 1) {
    // an integer texture filtered linearly (a new view's default) is incomplete and reads zero
    glBindTexture(GL_TEXTURE_2D, gbuffer_surface_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, scene_target, gbuffer_surface_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, scene_target, scene_depth, 0);
  check(gbuffer_fbo_, "surface");
  glGenFramebuffers(1, &shade_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, shade_fbo_);
  if (samples_ > 1) {
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, scene_color);
  } else {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_color, 0);
  }
  check(shade_fbo_, "shading");

  // OIT targets sharing the scene's depth: RGBA16F sums (weights are at most 100 times an
  // opacity, so a few dozen layers stay far inside half floats) and R16F revealage (a product of
  // factors, so float: 8-bit unorm would round after each layer and depend on their order)
  oit_reveal_ = RenderTexture(w, h, samples_, GL_R16F);
  glGenFramebuffers(1, &oit_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, oit_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, scene_target, oit_accum_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, scene_target, oit_reveal_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, scene_target, scene_depth, 0);
  const GLenum oit_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, oit_buffers);
  check(oit_fbo_, "transparency");

  // ambient occlusion from the scene's depth (sample 0 of a pixel), at half size (a quarter of the
  // pixels to shade: occlusion varies slowly): the raw (occlusion, view depth) and the blurred
  // occlusion, which the deferred pass reads with bilinear filtering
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

  if (options_.fxaa) {
    glGenTextures(1, &final_bytes_);
    glTextureView(final_bytes_, GL_TEXTURE_2D, final_color_, GL_RGBA8, 0, 1, 0, 1);
    glBindTexture(GL_TEXTURE_2D, final_bytes_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    fxaa_color_ = RenderTexture(w, h, 1, GL_RGBA8);
    glGenFramebuffers(1, &fxaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fxaa_fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fxaa_color_, 0);
    check(fxaa_fbo_, "anti-aliasing");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  // core profile draws need a bound vertex array, even the full-screen triangle's
  glGenVertexArrays(1, &empty_vao_);
  readback_.assign(static_cast<std::size_t>(w) * h * 4, 0);
}

void Renderer::Impl::CreatePrograms() {
  background_ = ShaderProgram::FromEmbedded("background");
  mesh_ = ShaderProgram::FromEmbedded("mesh", {"shaders/lighting.glsl"});
  gbuffer_ = ShaderProgram::FromEmbedded("gbuffer", {"shaders/surface.glsl"});
  // the programs that read the scene's depth and surfaces, compiled for its sample count
  std::vector<std::string> sampled_includes;
  if (samples_ > 1) sampled_includes.push_back("shaders/multisampled.glsl");
  std::vector<std::string> deferred_includes = sampled_includes;
  deferred_includes.push_back("shaders/surface.glsl");
  deferred_includes.push_back("shaders/lighting.glsl");
  deferred_ = ShaderProgram::FullScreen("deferred", deferred_includes);
  shadow_ = ShaderProgram::FromEmbedded("shadow");
  line_ = ShaderProgram::FromEmbedded("line");
  line_T_DW_ = line_.Uniform("u_T_DW");
  line_color_ = line_.Uniform("u_color_linear");
  bg_top_ = background_.Uniform("u_top_linear");
  bg_bottom_ = background_.Uniform("u_bottom_linear");
  bg_height_ = background_.Uniform("u_height_px");
  shadow_X_WM_ = shadow_.Uniform("u_X_WM");
  shadow_T_SW_ = shadow_.Uniform("u_T_SW");
  mu_.Find(mesh_);
  mesh_lights_.Find(mesh_);
  gu_.Find(gbuffer_);
  deferred_lights_.Find(deferred_);
  du_.Find(deferred_);
  ao_program_ = ShaderProgram::FullScreen("ao", sampled_includes);
  if (options_.fxaa) {
    fxaa_ = ShaderProgram::FullScreen("fxaa");
    glUseProgram(fxaa_.id());
    glUniform1i(fxaa_.Uniform("u_color"), static_cast<GLint>(kFxaaUnit));
  }
  ao_blur_program_ = ShaderProgram::FullScreen("ao_blur");
  composite_program_ = ShaderProgram::FullScreen("oit_composite");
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
  glUseProgram(deferred_.id());
  glUniform1i(deferred_.Uniform("u_surface"), static_cast<GLint>(kSurfaceUnit));
  glUniform1i(deferred_.Uniform("u_depth"), static_cast<GLint>(kDepthUnit));  // either form
  glUniform1i(deferred_.Uniform("u_ao_map"), static_cast<GLint>(kAoUnit));
  // where the colour buffer's samples lie in a pixel, for the deferred pass to put each where
  // its depth was found
  if (samples_ > 1) {
    std::array<GLfloat, 2 * kMaxMsaa> sample_xy{};
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    for (int s = 0; s < samples_; ++s) glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(s), &sample_xy[static_cast<std::size_t>(2 * s)]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glUniform2fv(du_.sample_xy, samples_, sample_xy.data());
  } else {
    const GLfloat centre[2] = {0.5f, 0.5f};
    glUniform2fv(du_.sample_xy, 1, centre);
  }
  glUniform1i(deferred_lights_.shadow_map, static_cast<GLint>(kShadowTextureUnit));
  glUseProgram(mesh_.id());
  glUniform1i(mesh_lights_.shadow_map, static_cast<GLint>(kShadowTextureUnit));
  glUseProgram(0);
}

const GpuMesh& Renderer::Impl::Upload(const TriangleMesh& m, bool frame_only) {
  const auto found = meshes_.find(&m);
  if (found != meshes_.end()) {
    if (found->second.identity == m.identity.value()) return found->second;
    // another mesh where a freed one was: the old copy goes
    Delete(found->second);
    meshes_.erase(found);
    edges_.erase(&m);
  }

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
  gpu.identity = m.identity.value();
  gpu.frame_only = frame_only;
  gpu.bounds_M = m.Bounds();
  gpu.index_count = static_cast<GLsizei>(m.indices.size());
  gpu.vertex_colors = !m.colors_linear.empty();
  if (gpu.index_count > 0) {
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    // the triangles first, then the vertices, each built, copied to GL and freed before the next,
    // so that a large mesh's peak holds one of them at a time
    {
      // a mesh kept for the run has its closed parts found once, to be drawn culled; a frame's
      // own (the reflector, a rope) is drawn whole, not worth the search every frame
      CullOrder order;
      if (!frame_only) {
        order = OrderForCulling(m);
        gpu.outward_count = static_cast<GLsizei>(order.outward_indices);
        gpu.inward_count = static_cast<GLsizei>(order.inward_indices);
      }
      const std::vector<std::uint32_t>& indices = frame_only ? m.indices : order.indices;
      glGenBuffers(1, &gpu.ibo);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);  // recorded in the vertex array
      glBufferStorage(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                      indices.data(), 0);
    }
    // interleaved p_MV, n_M and, if the mesh has them, colours: six or nine floats a vertex,
    // every byte written
    const std::size_t stride = gpu.vertex_colors ? 9 : 6;
    {
      std::vector<GLfloat> vertices(n * stride);
      for (std::size_t v = 0; v < n; ++v) {
        for (int k = 0; k < 3; ++k) {
          vertices[v * stride + static_cast<std::size_t>(k)] = m.positions_mm[v][k];
          vertices[v * stride + 3 + static_cast<std::size_t>(k)] = m.normals[v][k];
          if (gpu.vertex_colors) vertices[v * stride + 6 + static_cast<std::size_t>(k)] = m.colors_linear[v][k];
        }
      }
      glGenBuffers(1, &gpu.vbo);
      glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
      glBufferStorage(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GLfloat)), vertices.data(), 0);
    }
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
    DrawCulled(gpu);  // a closed part's far side from the light is behind its near side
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
  clock_.Mark("clear + background");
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
  const std::array<GLfloat, 16> T_DW_f = ToFloat(T_DW);
  const std::array<GLfloat, 16> T_SW_f = ToFloat(T_SW);
  const Eigen::Vector3f p_WEye = list.camera.p_WEye.cast<float>();
  const Eigen::Vector3f view_dir_W = -X_CW.block<1, 3>(2, 0).transpose().cast<float>();
  // the same lights in both programs that shade
  auto set_lighting = [&](const LightingUniforms& u) {
    glUniform3fv(u.p_WEye, 1, p_WEye.data());
    glUniform1i(u.light_count, light_count);
    glUniform3fv(u.l_W, kMaxLights, l_W.data());
    glUniform3fv(u.light_radiance, kMaxLights, radiance.data());
    glUniform3fv(u.ambient_sky_linear, 1, list.ambient_sky_linear.data());
    glUniform3fv(u.ambient_ground_linear, 1, list.ambient_ground_linear.data());
    glUniform3fv(u.env_floor_linear, 1, env_floor.data());
    glUniform1i(u.shadow_enabled, shadowed ? 1 : 0);
    glUniformMatrix4fv(u.T_SW, 1, GL_FALSE, T_SW_f.data());
    glUniform1f(u.shadow_texel_mm, static_cast<GLfloat>(texel_mm));
  };
  glUseProgram(mesh_.id());
  glUniformMatrix4fv(mu_.T_DW, 1, GL_FALSE, T_DW_f.data());
  set_lighting(mesh_lights_);
  glUniform3fv(mu_.view_dir_W, 1, view_dir_W.data());
  float oit_near_mm = 0.0f, oit_far_mm = 0.0f;
  const bool oit = TranslucentDepthRange(list, X_CW, &oit_near_mm, &oit_far_mm);
  const GLfloat oit_depth_mm[2] = {oit_near_mm, oit_far_mm};
  glUniform2fv(mu_.oit_depth_mm, 1, oit_depth_mm);
  glUniform1i(mu_.oit, 1);
  glUseProgram(deferred_.id());
  set_lighting(deferred_lights_);
  glUseProgram(gbuffer_.id());
  glUniformMatrix4fv(gu_.T_DW, 1, GL_FALSE, T_DW_f.data());
  glUniform3fv(gu_.view_dir_W, 1, view_dir_W.data());
  glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_depth_);

  // both faces drawn, since parts may be open shells
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  // the items of one kind in list order, with `u`'s program in use
  auto draw_items = [&](bool translucent, const MeshUniforms& u) {
    for (const DrawItem& item : list.items) {
      if (item.mesh == nullptr || (item.material.opacity < 1.0f) != translucent) continue;
      const GpuMesh& gpu = meshes_.at(item.mesh);
      if (gpu.index_count == 0) continue;
      const std::array<GLfloat, 16> X_WM_f = ToFloat(item.X_WM.matrix());
      glUniformMatrix4fv(u.X_WM, 1, GL_FALSE, X_WM_f.data());
      glUniform3fv(u.base_color_linear, 1, item.material.base_color_linear.data());
      glUniform1i(u.vertex_colors, gpu.vertex_colors ? 1 : 0);
      glUniform1i(u.unlit, item.material.unlit ? 1 : 0);
      glUniform1f(u.opacity, translucent ? std::max(item.material.opacity, 0.0f) : 1.0f);
      glUniform1f(u.metallic, item.material.metallic);
      glUniform1f(u.roughness, item.material.roughness);
      glUniform1f(u.knit_pitch_mm, translucent ? std::max(item.material.knit_pitch_mm, 0.0f) : 0.0f);
      glBindVertexArray(gpu.vao);
      if (translucent) {
        glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
      } else {
        DrawCulled(gpu);
      }
    }
  };
  // the opaque surfaces, into the surface buffers and the scene's depth (cleared above); with
  // feature lines the faces sit a little behind their edges' lines. The surface buffers are not
  // cleared: the deferred pass reads them only where the depth says a surface was drawn.
  clock_.Mark("opaque surfaces");
  glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_fbo_);
  if (list.feature_lines) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
  }
  draw_items(false, gu_);
  glDisable(GL_POLYGON_OFFSET_FILL);
  // occlusion from the opaque depth, then the opaque shading, which it darkens: both only where
  // the opaque items can be, since a pixel shaded costs even when it finds no surface (llvmpipe
  // runs both sides of a branch, so an early return saves nothing)
  const std::array<int, 4> box = OpaqueWindowBox(list, T_DW);
  if (box[2] > 0 && box[3] > 0) {
    if (list.ambient_occlusion) {
      clock_.Mark("occlusion + blur");
      DrawAmbientOcclusion(list.camera, T_DC, box);
    }
    clock_.Mark("opaque shading");
    DrawDeferred(list, X_CW, T_DC, box);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
  if (list.feature_lines) {
    clock_.Mark("feature lines");
    DrawFeatureLines(list, T_DW);
  }

  // the translucent ones in any order (weighted blended OIT): weighted premultiplied colour
  // summed into the accumulation, revealage multiplied by (1 - opacity), against the opaque depth
  // without writing it, then composited over the opaque colour
  if (oit) {
    clock_.Mark("translucent (OIT)");
    glBindFramebuffer(GL_FRAMEBUFFER, oit_fbo_);
    const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_COLOR, 1, one);
    glUseProgram(mesh_.id());
    glEnable(GL_BLEND);
    glBlendFunci(0, GL_ONE, GL_ONE);
    glBlendFunci(1, GL_ZERO, GL_ONE_MINUS_SRC_COLOR);
    glDepthMask(GL_FALSE);
    draw_items(true, mu_);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
    clock_.Mark("composite");
    Composite();
  }
  glBindVertexArray(0);
}

void Renderer::Impl::DrawDeferred(const DrawList& list, const Eigen::Matrix4d& X_CW, const Eigen::Matrix4d& T_DC,
                                  const std::array<int, 4>& box) {
  // once a pixel (multisampling off), into every sample of the scene's colour; no depth
  glBindFramebuffer(GL_FRAMEBUFFER, shade_fbo_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_MULTISAMPLE);
  glUseProgram(deferred_.id());
  glUniform1i(du_.samples, samples_);
  glUniform4f(du_.projection, static_cast<GLfloat>(T_DC(0, 0)), static_cast<GLfloat>(T_DC(1, 1)),
              static_cast<GLfloat>(T_DC(2, 2)), static_cast<GLfloat>(T_DC(2, 3)));
  glUniform1i(du_.orthographic, list.camera.orthographic ? 1 : 0);
  const Eigen::Matrix3f R_WC = X_CW.topLeftCorner<3, 3>().transpose().cast<float>();
  glUniformMatrix3fv(du_.R_WC, 1, GL_FALSE, R_WC.data());  // Eigen is column-major, as GL
  glUniform2f(du_.size_px, static_cast<GLfloat>(options_.width), static_cast<GLfloat>(options_.height));
  glUniform3fv(du_.top_linear, 1, list.background_top_linear.data());
  glUniform3fv(du_.bottom_linear, 1, list.background_bottom_linear.data());
  glUniform1i(du_.ao, list.ambient_occlusion ? 1 : 0);
  // T_DC(1, 1) is the NDC y per mm at depth 1 (perspective) or per mm (orthographic)
  glUniform1f(du_.mm_per_px, static_cast<GLfloat>(2.0 / (T_DC(1, 1) * options_.height)));
  const GLenum target = samples_ > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  glActiveTexture(GL_TEXTURE0 + kSurfaceUnit);
  glBindTexture(target, gbuffer_surface_);
  glActiveTexture(GL_TEXTURE0 + kDepthUnit);
  glBindTexture(target, samples_ > 1 ? msaa_depth_ : final_depth_);
  glActiveTexture(GL_TEXTURE0 + kAoUnit);
  glBindTexture(GL_TEXTURE_2D, ao_);
  glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
  glBindVertexArray(empty_vao_);
  glEnable(GL_SCISSOR_TEST);
  glScissor(box[0], box[1], box[2], box[3]);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_MULTISAMPLE);
  glEnable(GL_DEPTH_TEST);
}

std::array<int, 4> Renderer::Impl::OpaqueWindowBox(const DrawList& list, const Eigen::Matrix4d& T_DW) const {
  const int w = options_.width;
  const int h = options_.height;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const DrawItem& item : list.items) {
    if (item.mesh == nullptr || item.material.opacity < 1.0f) continue;
    const GpuMesh& gpu = meshes_.at(item.mesh);
    if (gpu.index_count == 0 || gpu.bounds_M.isEmpty()) continue;
    const Eigen::Matrix4d T_DM = T_DW * item.X_WM.matrix();
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector4d p_M(gpu.bounds_M.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)).cast<double>().homogeneous());
      const Eigen::Vector4d p_D = T_DM * p_M;
      // a corner at or behind the eye's plane projects nowhere useful: the whole picture
      if (!(p_D.w() > 1e-9)) return {0, 0, w, h};
      x0 = std::min(x0, p_D.x() / p_D.w());
      x1 = std::max(x1, p_D.x() / p_D.w());
      y0 = std::min(y0, p_D.y() / p_D.w());
      y1 = std::max(y1, p_D.y() / p_D.w());
    }
  }
  if (!(x0 <= x1 && y0 <= y1)) return {0, 0, 0, 0};
  // NDC to whole pixels, a pixel's margin either way, within the picture
  const int left = std::clamp(static_cast<int>(std::floor((x0 * 0.5 + 0.5) * w)) - 1, 0, w);
  const int right = std::clamp(static_cast<int>(std::ceil((x1 * 0.5 + 0.5) * w)) + 1, 0, w);
  const int bottom = std::clamp(static_cast<int>(std::floor((y0 * 0.5 + 0.5) * h)) - 1, 0, h);
  const int top = std::clamp(static_cast<int>(std::ceil((y1 * 0.5 + 0.5) * h)) + 1, 0, h);
  return {left, bottom, right - left, top - bottom};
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

void Renderer::Impl::DrawAmbientOcclusion(const Camera& camera, const Eigen::Matrix4d& T_DC,
                                          const std::array<int, 4>& box) {
  const int w = options_.width;
  const int h = options_.height;
  // the scene's depth read where it is (sample 0 of each pixel when multisampled): no copy, and
  // so no wait here for the surfaces to be drawn before the passes after them are issued
  // the half-size passes within the box, halved, with margins for what reads around a pixel:
  // the composite's bilinear tap (1), the blur's 4x4 (2 more), the normal's neighbours
  const int ao_w = (w + 1) / 2, ao_h = (h + 1) / 2;
  auto scissor = [&](int margin) {
    const int x0 = std::clamp(box[0] / 2 - margin, 0, ao_w), y0 = std::clamp(box[1] / 2 - margin, 0, ao_h);
    const int x1 = std::clamp((box[0] + box[2] + 1) / 2 + margin, 0, ao_w);
    const int y1 = std::clamp((box[1] + box[3] + 1) / 2 + margin, 0, ao_h);
    glScissor(x0, y0, x1 - x0, y1 - y0);
  };
  glEnable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(empty_vao_);

  // occlusion at half size: the camera frame from the depth, the disc's radius in pixels from
  // the projection
  glViewport(0, 0, ao_w, ao_h);
  scissor(4);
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
  glBindTexture(samples_ > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, samples_ > 1 ? msaa_depth_ : final_depth_);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  // the 4x4 depth-aware blur
  scissor(2);
  glBindFramebuffer(GL_FRAMEBUFFER, ao_fbo_);
  glUseProgram(ao_blur_program_.id());
  glUniform1f(ao_blur_program_.Uniform("u_tolerance_mm"), kAoBlurToleranceMm);
  glActiveTexture(GL_TEXTURE0 + kAoRawUnit);
  glBindTexture(GL_TEXTURE_2D, ao_raw_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
}

void Renderer::Impl::Composite() {
  // once a pixel, blended into every sample (see shaders/oit_composite.frag)
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : final_fbo_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_BLEND);
  // colour = src + dst * src.a; the frame's alpha stays 1
  glBlendFuncSeparate(GL_ONE, GL_SRC_ALPHA, GL_ZERO, GL_ONE);
  glUseProgram(composite_program_.id());
  glUniform1i(composite_program_.Uniform("u_multisampled"), samples_ > 1 ? 1 : 0);
  glUniform1i(composite_program_.Uniform("u_samples"), samples_);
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
      if (item.frame_mesh != nullptr) {
        // a frame's own mesh has this frame's positions on the triangles an earlier frame's had
        const std::uint64_t key = TopologyKey(*item.mesh);
        auto topology = frame_topologies_.find(key);
        if (topology == frame_topologies_.end()) {
          if (frame_topologies_.size() >= kMaxFrameTopologies) frame_topologies_.clear();
          topology = frame_topologies_.emplace(key, FindEdgeTopology(*item.mesh)).first;
        }
        found = edges_.insert_or_assign(item.mesh, EdgesOf(*item.mesh, topology->second)).first;
        fresh.push_back(item.mesh);
      } else {
        found = edges_.insert_or_assign(item.mesh, FindEdges(*item.mesh)).first;
      }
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
  gbuffer_ = ShaderProgram();
  deferred_ = ShaderProgram();
  fxaa_ = ShaderProgram();
  const GLuint framebuffers[] = {msaa_fbo_,  final_fbo_,   shadow_fbo_, oit_fbo_, ao_raw_fbo_,
                                 ao_fbo_,    gbuffer_fbo_, shade_fbo_,  fxaa_fbo_};
  glDeleteFramebuffers(static_cast<GLsizei>(std::size(framebuffers)), framebuffers);
  glDeleteRenderbuffers(1, &msaa_color_);
  // the views before the textures whose storage they show
  const GLuint textures[] = {gbuffer_surface_, final_bytes_, shadow_depth_, oit_accum_, oit_reveal_, ao_raw_,
                             ao_,              msaa_depth_,  final_depth_,  final_color_, fxaa_color_};
  glDeleteTextures(static_cast<GLsizei>(std::size(textures)), textures);
  glDeleteVertexArrays(1, &empty_vao_);
  clock_.Delete();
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
    impl_->clock_.Create();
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
  im.clock_.Start();
  im.clock_.Mark("uploads");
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
  if (shadowed) {
    im.clock_.Mark("shadow map");
    im.DrawShadowMap(list, T_SW);
  }
  im.DrawScene(list, shadowed, T_SW, texel_mm);

  // resolve: with GL_FRAMEBUFFER_SRGB on, samples are averaged in linear light, then encoded
  const int w = im.options_.width;
  const int h = im.options_.height;
  if (im.samples_ > 1) {
    im.clock_.Mark("MSAA resolve");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, im.msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, im.final_fbo_);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  // --fxaa: the picture's bytes through the FXAA pass (in sRGB, as stored: no decode, no encode)
  GLuint read_fbo = im.final_fbo_;
  if (im.options_.fxaa) {
    im.clock_.Mark("FXAA");
    glDisable(GL_FRAMEBUFFER_SRGB);
    glBindFramebuffer(GL_FRAMEBUFFER, im.fxaa_fbo_);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(im.fxaa_.id());
    glActiveTexture(GL_TEXTURE0 + kFxaaUnit);
    glBindTexture(GL_TEXTURE_2D, im.final_bytes_);
    glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
    glBindVertexArray(im.empty_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
    read_fbo = im.fxaa_fbo_;
  }
  // read the stored sRGB bytes as they are (no decode on the way out); the draw is timed to its
  // end (glFinish changes no pixel), the read-back from there
  im.clock_.Stop();
  glFinish();
  im.clock_.Read(&im.last_times_.passes);
  const std::chrono::steady_clock::time_point drawn = std::chrono::steady_clock::now();
  glDisable(GL_FRAMEBUFFER_SRGB);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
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
