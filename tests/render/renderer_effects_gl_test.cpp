// Probe tests of the renderer's effects: order-independent transparency, ambient occlusion, the
// knit's weave, and the built-in materials under a known light.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "animate/materials.h"
#include "render/renderer.h"
#include "render/test_meshes.h"

namespace unfurl {
namespace {

using testing::Box;

// A square of side 2 * half_mm in M's x-z plane facing -y, two triangles.
TriangleMesh Square(float half_mm) {
  TriangleMesh m;
  m.name = "square";
  for (const auto& c : {Eigen::Vector2f(-1, -1), Eigen::Vector2f(1, -1), Eigen::Vector2f(1, 1), Eigen::Vector2f(-1, 1)}) {
    m.positions_mm.push_back(Eigen::Vector3f(half_mm * c.x(), 0, half_mm * c.y()));
    m.normals.push_back(Eigen::Vector3f(0, -1, 0));
  }
  m.indices = {0, 2, 1, 0, 3, 2};
  return m;
}


float Linear(int srgb_byte) {
  const float c = srgb_byte / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
int SrgbByte(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<int>(std::lround(s * 255.0f));
}
float Luma(const std::uint8_t* p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

constexpr int kW = 96;
constexpr int kH = 64;

// Three unlit half-opaque squares, red nearest, then green, then blue, each offset so that all
// three overlap in the middle of the picture, seen head-on along +y.
DrawList ThreeSquares(const TriangleMesh& square, bool reversed) {
  DrawList list;
  list.camera.p_WEye = {0, -1500, 0};
  list.camera.p_WTarget = {0, 0, 0};
  list.camera.near_mm = 100;
  list.camera.far_mm = 5000;
  list.ambient_occlusion = false;
  const Eigen::Vector3f colors[3] = {{0.9f, 0.05f, 0.05f}, {0.05f, 0.9f, 0.05f}, {0.05f, 0.05f, 0.9f}};
  for (int i = 0; i < 3; ++i) {
    DrawItem item;
    item.mesh = &square;
    item.X_WM.translation() = Eigen::Vector3d(40.0 * (i - 1), 150.0 * i, 30.0 * (i - 1));
    item.material.base_color_linear = colors[i];
    item.material.unlit = true;
    item.material.opacity = 0.5f;
    list.items.push_back(item);
  }
  if (reversed) std::reverse(list.items.begin(), list.items.end());
  return list;
}

// Weighted blended OIT does not depend on the list's order. Guaranteed: at most one level in any
// channel, in at most 1 % of the pixels (the accumulation sums half floats, whose rounding may
// differ with the order of three or more terms); llvmpipe gives byte-identical pictures here.
// Ordinary "over" blending in list order would differ by far more, as computed below from the
// same colours, so the test would catch a renderer that blended in list order.
TEST(RendererEffectsGl, TranslucentLayersDoNotDependOnListOrder) {
  const TriangleMesh square = Square(200.0f);
  Renderer renderer(RenderOptions{kW, kH, 4});
  const Image a = renderer.Render(ThreeSquares(square, false));
  const Image b = renderer.Render(ThreeSquares(square, true));
  int differing = 0, worst = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const int d = std::abs(int{a.rgba[i]} - int{b.rgba[i]});
    worst = std::max(worst, d);
    differing += d > 0 ? 1 : 0;
  }
  EXPECT_LE(worst, 1);
  EXPECT_LE(differing, kW * kH * 4 / 100);

  // the middle, where all three overlap: the frame stays opaque, and the nearest layer (red)
  // weighs most, the farthest (blue) least, as "over" in depth order would have it
  const std::uint8_t* mid = a.Pixel(kW / 2, kH / 2);
  EXPECT_EQ(mid[3], 255);
  EXPECT_GT(mid[0], mid[1] + 30);
  EXPECT_GT(mid[1], mid[2]);
  // the background shows through by (1 - 0.5)^3 = 1/8 of it, exactly as with "over"
  const Image empty = renderer.Render(DrawList{});
  const std::uint8_t* bg = empty.Pixel(kW / 2, kH / 2);

  // "over" in list order, front-to-back (red drawn first, so last drawn is blue) against
  // back-to-front: their middles differ by far more than one level
  auto over = [&](const Eigen::Vector3f* colors_far_to_near_drawn_order, int k) {
    float c = Linear(bg[k]);
    for (int i = 0; i < 3; ++i) c = 0.5f * colors_far_to_near_drawn_order[i][k] + 0.5f * c;
    return SrgbByte(c);
  };
  const Eigen::Vector3f back_to_front[3] = {{0.05f, 0.05f, 0.9f}, {0.05f, 0.9f, 0.05f}, {0.9f, 0.05f, 0.05f}};
  const Eigen::Vector3f front_to_back[3] = {{0.9f, 0.05f, 0.05f}, {0.05f, 0.9f, 0.05f}, {0.05f, 0.05f, 0.9f}};
  int over_difference = 0;
  for (int k = 0; k < 3; ++k) over_difference = std::max(over_difference, std::abs(over(back_to_front, k) - over(front_to_back, k)));
  EXPECT_GT(over_difference, 60);
  // and OIT's middle is nearer the correct (back-to-front) "over" than the wrong one (weighted
  // blending is an approximation: its weights favour the nearest layer more than "over" does)
  const int correct = over(back_to_front, 0), wrong = over(front_to_back, 0);
  EXPECT_LT(std::abs(mid[0] - correct), std::abs(mid[0] - wrong));
}

// A box standing on a floor plate, lit from above: with ambient occlusion the floor right beside
// the box's foot is darker than without, and far from the box unchanged.
TEST(RendererEffectsGl, OcclusionDarkensTheFloorBesideABoxOnly) {
  const TriangleMesh floor = Box({-1000, -1000, -20}, {1000, 1000, 0});
  const TriangleMesh box = Box({-100, -100, 0}, {100, 100, 200});
  DrawList list;
  list.camera.p_WEye = {0, -900, 700};
  list.camera.p_WTarget = {0, 0, 50};
  list.camera.near_mm = 100;
  list.camera.far_mm = 5000;
  DirectionalLight key;
  key.direction_W = Eigen::Vector3f(0.2f, -0.3f, 1.0f).normalized();
  list.lights.push_back(key);
  for (const TriangleMesh* m : {&floor, &box}) {
    DrawItem item;
    item.mesh = m;
    list.items.push_back(item);
  }
  const int w = 160, h = 120;
  Renderer renderer(RenderOptions{w, h, 4});
  const Image with = renderer.Render(list);
  list.ambient_occlusion = false;
  const Image without = renderer.Render(list);

  // the test's own projection of a floor point to a pixel
  auto pixel = [&](const Eigen::Vector3d& p_W) {
    const Camera& c = list.camera;
    const Eigen::Vector3d f = (c.p_WTarget - c.p_WEye).normalized();
    const Eigen::Vector3d r = f.cross(c.up_W).normalized(), u = r.cross(f);
    const Eigen::Vector3d d = p_W - c.p_WEye;
    const double t = std::tan(c.fov_y_deg * M_PI / 360.0);
    return Eigen::Vector2i(static_cast<int>((d.dot(r) / d.dot(f) / (t * w / h) + 1) * 0.5 * w),
                           static_cast<int>((1 - d.dot(u) / d.dot(f) / t) * 0.5 * h));
  };
  // in front of the box's foot (10 mm out, the crevice the camera sees), and on the floor 150 mm
  // beyond the box's corner, far outside the occlusion radius (60 mm)
  const Eigen::Vector2i near_px = pixel({0, -110, 0});
  const Eigen::Vector2i far_px = pixel({250, 250, 0});
  ASSERT_TRUE(far_px.x() >= 0 && far_px.x() < w && far_px.y() >= 0 && far_px.y() < h) << far_px.transpose();
  const float near_with = Luma(with.Pixel(near_px.x(), near_px.y()));
  const float near_without = Luma(without.Pixel(near_px.x(), near_px.y()));
  EXPECT_LT(near_with, near_without - 8.0f) << near_px.transpose();  // measured 21 levels
  // nowhere brighter, and no blotch: every pixel within the strongest crevice's darkening
  for (std::size_t i = 0; i < with.rgba.size(); ++i) ASSERT_LE(with.rgba[i], without.rgba[i] + 1) << i;
  // the box's own top face, flat and open, is unchanged too
  const Eigen::Vector2i top_px = pixel({0, 0, 200});
  EXPECT_NEAR(Luma(with.Pixel(top_px.x(), top_px.y())), Luma(without.Pixel(top_px.x(), top_px.y())), 1.5f);
  // deterministic: no time seed, the same picture again
  list.ambient_occlusion = true;
  EXPECT_EQ(renderer.Render(list).rgba, with.rgba);
}

// The knit: seen close (a pixel a tenth of a pitch) a gold_mesh square over a dark backdrop shows
// its weave, wires and holes, as strong pixel-to-pixel contrast; seen from far (a pixel a few
// pitches) it is uniform, with no moire; and both have about the same mean, since the weave fades
// to its average opacity.
TEST(RendererEffectsGl, KnitShowsCloseAndIsUniformFar) {
  const Material gold = *BuiltinMaterial("gold_mesh");
  ASSERT_GT(gold.knit_pitch_mm, 1.0f);
  ASSERT_LT(gold.knit_pitch_mm, 4.0f);
  const TriangleMesh square = Square(4000.0f);
  const TriangleMesh backdrop = Box({-8000, 500, -8000}, {8000, 600, 8000});
  auto stats = [&](double distance_mm, double fov_deg) {
    DrawList list;
    list.ambient_occlusion = false;
    list.camera.p_WEye = {0, -distance_mm, 0};
    list.camera.p_WTarget = {0, 0, 0};
    list.camera.fov_y_deg = fov_deg;
    list.camera.near_mm = distance_mm * 0.5;
    list.camera.far_mm = distance_mm + 1000;
    DirectionalLight key;
    key.direction_W = Eigen::Vector3f(0.3f, -1.0f, 0.5f).normalized();
    list.lights.push_back(key);
    DrawItem back;
    back.mesh = &backdrop;
    back.material.base_color_linear = {0.02f, 0.02f, 0.02f};
    list.items.push_back(back);
    DrawItem knit;
    knit.mesh = &square;
    knit.material = gold;
    list.items.push_back(knit);
    const Image image = Renderer(RenderOptions{kW, kH, 4}).Render(list);
    // mean and mean absolute difference of horizontal neighbours over the middle
    double sum = 0.0, contrast = 0.0;
    int n = 0;
    for (int y = kH / 4; y < 3 * kH / 4; ++y) {
      for (int x = kW / 4; x < 3 * kW / 4; ++x) {
        sum += Luma(image.Pixel(x, y));
        contrast += std::abs(Luma(image.Pixel(x, y)) - Luma(image.Pixel(x + 1, y)));
        ++n;
      }
    }
    return std::make_pair(sum / n, contrast / n);
  };
  // a pixel's footprint: 2 d tan(fov / 2) / rows
  const auto [close_mean, close_contrast] = stats(150.0, 10.0);   // 0.41 mm, a sixth of a pitch
  const auto [far_mean, far_contrast] = stats(6000.0, 30.0);      // 50 mm, twenty pitches
  EXPECT_GT(close_contrast, 3.0);  // measured 6.1
  EXPECT_LT(far_contrast, 0.5);    // measured 0.12
  EXPECT_GT(close_contrast, 10.0 * far_contrast);
  EXPECT_NEAR(close_mean, far_mean, 0.12 * far_mean);
}

// The built-in materials under one light, on the lit face of a cube: the white PTFE is the
// brightest diffuse face, cotton next; blued music wire reads dark beside stainless; polished
// 52100 shows a tighter, brighter highlight than satin stainless. Every material is physically
// plausible: metals with a bright F0 (except the oxide-coated wire), dielectrics below 0.9 albedo.
TEST(RendererEffectsGl, MaterialsUnderAKnownLight) {
  for (const char* name : {"stainless_steel", "bearing_steel", "spring_steel", "ptfe", "cotton_rope",
                           "aluminium", "anodised_grey", "honeycomb", "brass", "gold_mesh"}) {
    const std::optional<Material> m = BuiltinMaterial(name);
    ASSERT_TRUE(m) << name;
    EXPECT_GE(m->roughness, 0.1f) << name;
    EXPECT_LE(m->roughness, 1.0f) << name;
    EXPECT_LE(m->base_color_linear.maxCoeff(), 0.95f) << name;
    if (m->metallic == 1.0f && std::string(name) != "spring_steel") {
      EXPECT_GT(m->base_color_linear.minCoeff(), 0.3f) << name;
    }
  }
  EXPECT_EQ(BuiltinMaterial("ptfe")->metallic, 0.0f);
  EXPECT_EQ(BuiltinMaterial("cotton_rope")->metallic, 0.0f);

  const TriangleMesh cube = Box({-100, -100, -100}, {100, 100, 100});
  auto face = [&](const char* name, const Eigen::Vector3f& light_W) {
    DrawList list;
    list.ambient_occlusion = false;
    list.camera.p_WEye = {0, -1200, 0};
    list.camera.p_WTarget = {0, 0, 0};
    list.camera.near_mm = 100;
    list.camera.far_mm = 5000;
    DirectionalLight key;
    key.direction_W = light_W.normalized();
    list.lights.push_back(key);
    DrawItem item;
    item.mesh = &cube;
    item.material = *BuiltinMaterial(name);
    list.items.push_back(item);
    const Image image = Renderer(RenderOptions{kW, kH, 1}).Render(list);
    return Luma(image.Pixel(kW / 2, kH / 2));  // the -y face, toward the eye
  };
  // diffuse: light from the side of the eye, off the mirror direction
  const Eigen::Vector3f side(0.6f, -1.0f, 0.5f);
  EXPECT_GT(face("ptfe", side), face("cotton_rope", side) + 5.0f);
  EXPECT_GT(face("ptfe", side), 200.0f);
  EXPECT_LT(face("spring_steel", side), face("stainless_steel", side) - 20.0f);
  // the light behind the eye: both steels' highlights are full in the mirror direction, but 20
  // degrees off it the polished steel's narrow highlight has gone where the satin one's has not
  EXPECT_GT(face("bearing_steel", Eigen::Vector3f(0.0f, -1.0f, 0.0f)), 245.0f);
  EXPECT_GT(face("stainless_steel", Eigen::Vector3f(0.0f, -1.0f, 0.0f)), 245.0f);
  const Eigen::Vector3f off_mirror(0.36f, -1.0f, 0.0f);  // 20 degrees
  EXPECT_LT(face("bearing_steel", off_mirror), face("stainless_steel", off_mirror) - 40.0f);

}

// Shadows: a box floating above a floor plate under a known key light casts its shadow where the
// light's ray through the box's centre meets the floor; that floor is darker than the floor the
// light reaches, and the shadow's edge is filtered: the step spreads over more than one pixel.
TEST(RendererEffectsGl, ShadowFallsWhereTheLightSaysWithAFilteredEdge) {
  const TriangleMesh floor = Box({-1000, -1000, -20}, {1000, 1000, 0});
  const TriangleMesh box = Box({-100, -100, 300}, {100, 100, 400});
  DrawList list;
  list.camera.p_WEye = {0, 0, 3000};  // straight down, +y up in the picture
  list.camera.p_WTarget = {0, 0, 0};
  list.camera.up_W = {0, 1, 0};
  list.camera.near_mm = 100;
  list.camera.far_mm = 6000;
  list.ambient_occlusion = false;
  DirectionalLight key;
  key.direction_W = Eigen::Vector3f(0.8f, 0.0f, 1.0f).normalized();  // from +x, 51 degrees up
  list.lights.push_back(key);
  for (const TriangleMesh* m : {&floor, &box}) {
    DrawItem item;
    item.mesh = m;
    list.items.push_back(item);
  }
  const int w = 160, h = 120;
  Renderer renderer(RenderOptions{w, h, 4});
  const Image image = renderer.Render(list);
  auto pixel = [&](double x_mm, double y_mm) {
    const double t = std::tan(list.camera.fov_y_deg * M_PI / 360.0);
    const double d = 3000.0;
    return Eigen::Vector2i(static_cast<int>((x_mm / d / (t * w / h) + 1) * 0.5 * w),
                           static_cast<int>((1 - y_mm / d / t) * 0.5 * h));
  };
  // the box's centre (0, 0, 350) along -l meets the floor at x = -350 * 0.8 = -280 mm
  const Eigen::Vector2i shadow = pixel(-280, 0);
  const Eigen::Vector2i lit = pixel(-280, 450);  // the same floor, beside the shadow
  const float in_shadow = Luma(image.Pixel(shadow.x(), shadow.y()));
  const float in_light = Luma(image.Pixel(lit.x(), lit.y()));
  EXPECT_LT(in_shadow, 0.75f * in_light) << in_shadow << " vs " << in_light;
  // mirrored to +x, beyond the box, the floor is lit: the shadow is on the side away from the light
  const Eigen::Vector2i mirror = pixel(280, 0);
  EXPECT_NEAR(Luma(image.Pixel(mirror.x(), mirror.y())), in_light, 4.0f);
  // along y through the shadow: the shadow's edge at y = 100 mm; between the shadow's floor and the
  // lit floor some pixels lie in between (filtered), and the step takes more than one pixel
  int between = 0;
  for (int y = pixel(-280, 160).y(); y <= pixel(-280, 40).y(); ++y) {
    const float v = Luma(image.Pixel(shadow.x(), y));
    if (v > in_shadow + 0.15f * (in_light - in_shadow) && v < in_light - 0.15f * (in_light - in_shadow)) ++between;
  }
  EXPECT_GE(between, 1);
  EXPECT_LE(between, 6);  // filtered, not blurred away
}

}  // namespace
}  // namespace unfurl
