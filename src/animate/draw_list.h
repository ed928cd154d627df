// The seam between motion and pixels (MuJoCo's mjvScene): meshes with world poses and materials,
// one camera and lights. The renderer's only input; it knows no mechanism, rib or antenna.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/mesh.h"

namespace unfurl {

// Metallic/roughness material; colours in linear light.
struct Material {
  Eigen::Vector3f base_color_linear{0.8f, 0.8f, 0.8f};
  float metallic = 0.0f;
  float roughness = 0.5f;
  // below 1: drawn after everything opaque, blended over it and casting no shadow (the knit mesh)
  float opacity = 1.0f;
  // drawn in its base (or vertex) colour as it is, without light: a false-colour map
  bool unlit = false;
  // a knit's loop pitch (mm; 0 = none): close up, the translucent surface shows a procedural
  // weave of wires and see-through holes whose mean opacity is `opacity`; fading to that uniform
  // mean where a pixel covers about half a pitch or more, so it never aliases
  float knit_pitch_mm = 0.0f;
};

struct DrawItem {
  // owned elsewhere, alive for the whole run and never changed; or, for geometry made for this
  // frame alone (a rope, the reflector's gores), the mesh `frame_mesh` holds
  const TriangleMesh* mesh = nullptr;
  std::shared_ptr<const TriangleMesh> frame_mesh;  // when set, mesh == frame_mesh.get()
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  // mesh frame M in world W, mm
  Material material;
  // what the item shows, for overlays that point at it (MuJoCo's mjvGeom objtype/objid): the
  // scene's part index and its instance (the rib or loop), kReflectorItem, kRopeItem (with the
  // rib as its instance where each rib has its own rope), or -1; the renderer ignores them
  static constexpr int kReflectorItem = -2;
  static constexpr int kRopeItem = -3;
  int part = -1;
  int instance = 0;
};

// A perspective (or orthographic) camera in world coordinates, millimetres.
struct Camera {
  Eigen::Vector3d p_WEye{0, -3000, 1500};
  Eigen::Vector3d p_WTarget{0, 0, 0};
  Eigen::Vector3d up_W{0, 0, 1};
  double fov_y_deg = 30.0;
  double near_mm = 10.0;
  double far_mm = 100000.0;
  // orthographic: parallel rays along the eye-to-target line, the picture ortho_half_height_mm
  // high either side of the target (fov_y_deg unused); for CAD-like front, side and top views
  bool orthographic = false;
  double ortho_half_height_mm = 1000.0;
};

// A directional light; direction_W points from the scene toward the light.
struct DirectionalLight {
  Eigen::Vector3f direction_W{0, 0, 1};
  Eigen::Vector3f color_linear{1, 1, 1};
  float intensity = 1.0f;
};

struct DrawList {
  std::vector<DrawItem> items;
  // dark lines, as CAD drawings show them, on every opaque item: its silhouette from the camera,
  // its creases (faces meeting at more than 30 degrees) and its open edges
  bool feature_lines = false;
  // screen-space ambient occlusion over the opaque parts: crevices, roots and joints read darker
  bool ambient_occlusion = true;
  Camera camera;
  std::vector<DirectionalLight> lights;
  Eigen::Vector3f ambient_sky_linear{0.20f, 0.22f, 0.26f};     // hemisphere light from +z
  Eigen::Vector3f ambient_ground_linear{0.08f, 0.07f, 0.06f};  // and from -z
  Eigen::Vector3f background_top_linear{0.55f, 0.62f, 0.72f};
  Eigen::Vector3f background_bottom_linear{0.95f, 0.95f, 0.96f};
};

}  // namespace unfurl
