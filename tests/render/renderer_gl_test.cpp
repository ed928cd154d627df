// Probe tests of the OSMesa renderer: background colours, a cube's shading and placement,
// determinism, what MSAA changes, and the messages of its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/warning.h"
#include "render/embedded_shaders.h"
#include "render/renderer.h"
#include "render/shader_program.h"
#include "render/test_meshes.h"

namespace unfurl {
namespace {

using testing::Cube;


int SrgbByte(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<int>(std::lround(s * 255.0f));
}

int MaxChannelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int{a[k]} - int{b[k]}));
  return d;
}

float Luma(const std::uint8_t* p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

// A test-side projection, written independently of the renderer: world point to pixel,
// x to the right, y down from the top row.
Eigen::Vector2d ProjectToPixel(const Camera& camera, int w, int h, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d forward = (camera.p_WTarget - camera.p_WEye).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up_W).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3d d = p_W - camera.p_WEye;
  const double t = std::tan(camera.fov_y_deg * M_PI / 360.0);
  const double x_ndc = d.dot(right) / d.dot(forward) / (t * w / h);
  const double y_ndc = d.dot(up) / d.dot(forward) / t;
  return {(x_ndc + 1.0) * 0.5 * w, (1.0 - y_ndc) * 0.5 * h};
}

constexpr int kW = 64;
constexpr int kH = 48;

class RendererTest : public ::testing::Test {
 protected:
  RendererTest() : cube_(Cube(100.0f)) {
    list_.camera.p_WEye = {600, -1200, 500};
    list_.camera.p_WTarget = {0, 0, 0};
    list_.camera.near_mm = 10;
    list_.camera.far_mm = 10000;
    DirectionalLight key;
    key.direction_W = Eigen::Vector3f(1.0f, 0.3f, 0.6f).normalized();  // lights +x, not -y
    list_.lights.push_back(key);
    DrawItem item;
    item.mesh = &cube_;
    list_.items.push_back(item);
  }

  static Image Render(const DrawList& list, int msaa = 4) {
    Renderer renderer(RenderOptions{kW, kH, msaa});
    return renderer.Render(list);
  }

  TriangleMesh cube_;
  DrawList list_;
};

TEST(RendererGl, EmptyListIsTheGradientAndOpaque) {
  DrawList list;
  list.background_top_linear = {0.10f, 0.30f, 0.70f};
  list.background_bottom_linear = {0.90f, 0.60f, 0.20f};
  Renderer renderer(RenderOptions{kW, kH, 4});
  const Image image = renderer.Render(list);
  ASSERT_EQ(image.width, kW);
  ASSERT_EQ(image.height, kH);
  ASSERT_EQ(image.rgba.size(), std::size_t{kW} * kH * 4);
  for (int y = 0; y < kH; ++y) {
    // row centres interpolate from the top colour (row 0) to the bottom colour (last row)
    const float t = static_cast<float>(y) / (kH - 1);
    const Eigen::Vector3f expected =
        (1.0f - t) * list.background_top_linear + t * list.background_bottom_linear;
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      for (int k = 0; k < 3; ++k) {
        ASSERT_NEAR(p[k], SrgbByte(expected[k]), 2)
            << "pixel " << x << "," << y << " channel " << k;
      }
      ASSERT_EQ(p[3], 255);
    }
  }
}

TEST(RendererGl, TopAndBottomRowsAreTheBackgroundColours) {
  DrawList list;
  Renderer renderer(RenderOptions{kW, kH, 1});
  const Image image = renderer.Render(list);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(image.Pixel(5, 0)[k], SrgbByte(list.background_top_linear[k]), 2);
    EXPECT_NEAR(image.Pixel(5, kH - 1)[k], SrgbByte(list.background_bottom_linear[k]), 2);
  }
}

TEST_F(RendererTest, CubeCoversTheCentreAndItsLitSideIsBrighter) {
  const Image empty = Render(DrawList{});
  const Image image = Render(list_);
  EXPECT_GT(MaxChannelDifference(image.Pixel(kW / 2, kH / 2), empty.Pixel(kW / 2, kH / 2)), 20);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);

  // centres of the +x face (lit, n.l = 0.83) and the -y face (n.l < 0: ambient only)
  const Eigen::Vector2d lit = ProjectToPixel(list_.camera, kW, kH, {100, 0, 0});
  const Eigen::Vector2d unlit = ProjectToPixel(list_.camera, kW, kH, {0, -100, 0});
  const std::uint8_t* p_lit = image.Pixel(static_cast<int>(lit.x()), static_cast<int>(lit.y()));
  const std::uint8_t* p_unlit =
      image.Pixel(static_cast<int>(unlit.x()), static_cast<int>(unlit.y()));
  EXPECT_GT(Luma(p_lit), Luma(p_unlit) + 40.0f);
  EXPECT_GT(Luma(p_unlit), 10.0f);  // the ambient keeps the unlit side from black
}

// centroid x of the pixels that differ from the background
double SilhouetteCentroidX(const Image& image, const Image& empty) {
  double sum = 0.0;
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (MaxChannelDifference(image.Pixel(x, y), empty.Pixel(x, y)) > 3) {
        sum += x;
        ++count;
      }
    }
  }
  EXPECT_GT(count, 0);
  return count > 0 ? sum / count : 0.0;
}

TEST_F(RendererTest, MovingTheCubeRightMovesItsSilhouetteRight) {
  list_.camera.p_WEye = {0, -1500, 300};
  const Image empty = Render(DrawList{});
  const double x0 = SilhouetteCentroidX(Render(list_), empty);
  list_.items[0].X_WM.translation() = Eigen::Vector3d(150, 0, 0);
  const double x1 = SilhouetteCentroidX(Render(list_), empty);
  // 150 mm at 1500 mm with fov 30 deg and 48 rows: about 150 / (2 * 1500 * tan 15) * 48 = 9 px
  EXPECT_GT(x1, x0 + 5.0);
  EXPECT_NEAR(x0, kW / 2.0, 1.5);
}

TEST_F(RendererTest, RendersAreByteIdentical) {
  Renderer renderer(RenderOptions{kW, kH, 4});
  const Image a = renderer.Render(list_);
  const Image b = renderer.Render(list_);
  EXPECT_EQ(a.rgba, b.rgba);
  // a fresh renderer, which uploads everything anew, too
  EXPECT_EQ(a.rgba, Render(list_).rgba);
}

// A frame's own mesh is drawn from its current contents every frame, not from a stale upload:
// the same renderer draws a changed frame mesh where a fresh renderer draws it.
TEST_F(RendererTest, FrameMeshesAreUploadedForTheirFrameOnly) {
  Renderer renderer(RenderOptions{kW, kH, 4});
  DrawList list = list_;
  for (const float half : {100.0f, 40.0f, 160.0f}) {
    auto mesh = std::make_shared<TriangleMesh>(Cube(half));
    list.items[0].frame_mesh = mesh;
    list.items[0].mesh = mesh.get();
    const Image image = renderer.Render(list);
    DrawList fixed = list_;
    const TriangleMesh cube = Cube(half);
    fixed.items[0].mesh = &cube;
    EXPECT_EQ(image.rgba, Render(fixed).rgba) << half;
  }
  // and persistent meshes stay as they were uploaded alongside
  EXPECT_EQ(renderer.Render(list_).rgba, Render(list_).rgba);
}

// A frame's own mesh, rebuilt each frame on the same triangles (a rope, the gores), has its edges'
// joins found once and its lines drawn where its corners are this frame: a smaller cube the next
// frame draws the same bytes as a fresh renderer draws it.
TEST_F(RendererTest, AFrameMeshsLinesFollowItsCornersFromFrameToFrame) {
  DrawList list = list_;
  list.feature_lines = true;
  Renderer renderer(RenderOptions{kW, kH, 1});
  for (const float half : {100.0f, 40.0f, 70.0f}) {
    auto mesh = std::make_shared<TriangleMesh>(Cube(half));
    list.items[0].frame_mesh = mesh;
    list.items[0].mesh = mesh.get();
    const Image drawn = renderer.Render(list);
    Renderer fresh(RenderOptions{kW, kH, 1});
    EXPECT_EQ(drawn.rgba, fresh.Render(list).rgba) << half;
  }
}

// A mesh freed and another made at the same address is drawn as itself, not as the first one's
// copy on the GPU (the renderer's cache is keyed by address and checked by MeshIdentity).
TEST_F(RendererTest, AnotherMeshAtAFreedMeshsAddressIsDrawnAsItself) {
  std::optional<TriangleMesh> slot;
  slot.emplace(Cube(100.0f));
  const TriangleMesh* first = &*slot;
  DrawList list = list_;
  list.items[0].mesh = first;
  Renderer renderer(RenderOptions{kW, kH, 1});
  const Image big = renderer.Render(list);
  slot.reset();
  slot.emplace(Cube(40.0f));
  ASSERT_EQ(&*slot, first);  // the same address
  const Image small = renderer.Render(list);
  DrawList fresh = list_;
  const TriangleMesh small_cube = Cube(40.0f);
  fresh.items[0].mesh = &small_cube;
  EXPECT_EQ(small.rgba, Render(fresh, 1).rgba);
  EXPECT_NE(small.rgba, big.rgba);
}

// Per-vertex colours replace the material's base colour: a cube coloured red per vertex renders
// red where a grey one renders grey, with the same lighting.
TEST_F(RendererTest, VertexColoursReplaceTheBaseColour) {
  TriangleMesh red = cube_;
  red.colors_linear.assign(red.positions_mm.size(), Eigen::Vector3f(0.8f, 0.02f, 0.02f));
  DrawList list = list_;
  list.items[0].mesh = &red;
  const Image coloured = Render(list);
  const Image grey = Render(list_);
  const std::uint8_t* c = coloured.Pixel(kW / 2, kH / 2);
  const std::uint8_t* g = grey.Pixel(kW / 2, kH / 2);
  EXPECT_GT(c[0], c[1] + 60);
  EXPECT_LT(std::abs(int{g[0]} - int{g[1]}), 8);
  // a colour count that does not match is refused, naming the mesh
  red.colors_linear.pop_back();
  Renderer renderer(RenderOptions{kW, kH, 1});
  try {
    renderer.Render(list);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "error: mesh 'cube': 23 colours for 24 positions");
  }
}

// An unlit opaque item shows its base colour as it is, through the deferred pass's packed surface
// (colour stored square-root encoded in 8 bits): dark, middle and bright colours, per vertex and
// per material, at 1 and 4 samples, each within one sRGB step of the exact encoding.
TEST_F(RendererTest, UnlitOpaqueColoursSurviveTheSurfacePacking) {
  for (const int msaa : {1, 4}) {
    for (const float v : {0.001f, 0.02f, 0.18f, 0.5f, 0.97f}) {
      for (const bool per_vertex : {false, true}) {
        const Eigen::Vector3f colour(v, 0.5f * v, 1.0f - v);
        TriangleMesh mesh = cube_;
        DrawList list = list_;
        list.ambient_occlusion = false;
        list.items[0].material.unlit = true;
        if (per_vertex) {
          mesh.colors_linear.assign(mesh.positions_mm.size(), colour);
          list.items[0].mesh = &mesh;
        } else {
          list.items[0].material.base_color_linear = colour;
        }
        const Image image = Render(list, msaa);
        const std::uint8_t* p = image.Pixel(kW / 2, kH / 2);
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(int{p[k]}, SrgbByte(colour[k]), 1) << "msaa " << msaa << ", " << v << ", channel " << k
                                                         << (per_vertex ? ", per vertex" : "");
        }
      }
    }
  }
}

// FXAA (--fxaa) smooths the cube's silhouette at one sample a pixel and leaves the rest alone: the
// faces' middles and the background are the same bytes as without it, the edge gets pixels
// between the two sides it did not have, every pixel stays within its 3x3 neighbourhood's range,
// and it is deterministic.
TEST_F(RendererTest, FxaaSmoothsEdgesAndLeavesFlatAreasAlone) {
  const Image plain = Render(list_, 1);
  RenderOptions options{kW, kH, 1};
  options.fxaa = true;
  Renderer renderer(options);
  const Image smoothed = renderer.Render(list_);
  EXPECT_EQ(renderer.Render(list_).rgba, smoothed.rgba);
  int changed = 0;
  for (int y = 1; y + 1 < kH; ++y) {
    for (int x = 1; x + 1 < kW; ++x) {
      int low = 255, high = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int l = static_cast<int>(Luma(plain.Pixel(x + dx, y + dy)));
          low = std::min(low, l);
          high = std::max(high, l);
        }
      }
      const int change = MaxChannelDifference(plain.Pixel(x, y), smoothed.Pixel(x, y));
      if (change > 2) ++changed;
      // a flat neighbourhood (the gradient's rows differ by a step at most) is left as it is
      if (high - low <= 2) {
        EXPECT_EQ(change, 0) << x << "," << y;
      }
      const float l = Luma(smoothed.Pixel(x, y));
      EXPECT_GE(l, low - 2.0f) << x << "," << y;
      EXPECT_LE(l, high + 2.0f) << x << "," << y;
    }
  }
  EXPECT_GT(changed, 10);            // the silhouette was smoothed
  EXPECT_LT(changed, kW * kH / 4);   // the faces and background were not
}

// A translucent item blends over what is behind it, premultiplied: half-opaque white over the
// background lands between the two, and it casts no shadow on what is under it.
TEST_F(RendererTest, TranslucentItemsBlendOverTheBackground) {
  const Image empty = Render(DrawList{}, 1);
  DrawList list = list_;
  list.items[0].material.base_color_linear = Eigen::Vector3f(1, 1, 1);
  const Image opaque = Render(list, 1);
  list.items[0].material.opacity = 0.5f;
  const Image half = Render(list, 1);
  const std::uint8_t* bg = empty.Pixel(kW / 2, kH / 2);
  const std::uint8_t* op = opaque.Pixel(kW / 2, kH / 2);
  const std::uint8_t* h = half.Pixel(kW / 2, kH / 2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(h[k], std::min(bg[k], op[k]) + 5) << k;
    EXPECT_LT(h[k], std::max(bg[k], op[k]) - 5) << k;
  }
  EXPECT_EQ(h[3], 255);  // the frame stays opaque
}

// Orthographic: the cube's silhouette keeps its size however far back the eye is, and its width
// in pixels is its size over the picture's height in mm; in perspective it shrinks with distance.
TEST_F(RendererTest, OrthographicSilhouetteKeepsItsSizeWithDistance) {
  const Image empty = Render(DrawList{});
  auto covered_columns = [&](const Image& image) {
    int columns = 0;
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, kH / 2);
      if (MaxChannelDifference(p, empty.Pixel(x, kH / 2)) > 40) ++columns;
    }
    return columns;
  };
  DrawList list = list_;
  list.camera.p_WTarget = {0, 0, 0};
  list.camera.orthographic = true;
  list.camera.ortho_half_height_mm = 200;  // 48 rows over 400 mm: 8.33 mm a row
  std::vector<int> widths;
  for (const double distance : {600.0, 3000.0}) {
    list.camera.p_WEye = {0, -distance, 0};
    list.camera.near_mm = 10;
    list.camera.far_mm = distance + 1000;
    widths.push_back(covered_columns(Render(list)));
  }
  EXPECT_EQ(widths[0], widths[1]);
  EXPECT_NEAR(widths[0], 200.0 / (400.0 / kH), 1.5);  // the 200 mm face: 24 px
  list.camera.orthographic = false;
  list.camera.p_WEye = {0, -600, 0};
  const int near = covered_columns(Render(list));
  list.camera.p_WEye = {0, -3000, 0};
  EXPECT_GT(near, covered_columns(Render(list)) + 10);
}

// Feature lines draw the cube's outline and its edges dark, and leave the middle of its faces as
// they were.
TEST_F(RendererTest, FeatureLinesDrawTheCubesEdgesDark) {
  const Image plain = Render(list_);
  DrawList lined = list_;
  lined.feature_lines = true;
  const Image with_lines = Render(lined);
  // pixels the lines darken by more than a quarter of the scale: the outline's ~ 4 x 20 px and the
  // edges between the three faces seen
  int darker = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) darker += Luma(plain.Pixel(x, y)) - Luma(with_lines.Pixel(x, y)) > 64.0f ? 1 : 0;
  }
  EXPECT_GT(darker, 40);
  // the face toward the camera, away from its edges, keeps its colour
  const Eigen::Vector2d c = ProjectToPixel(list_.camera, kW, kH, Eigen::Vector3d(30, -100, 20));
  const int x = static_cast<int>(c.x()), y = static_cast<int>(c.y());
  EXPECT_LE(MaxChannelDifference(plain.Pixel(x, y), with_lines.Pixel(x, y)), 2);
  // deterministic, and a frame's own mesh gets its lines too (it is drawn with its back faces,
  // which the kept cube's culling skips, so a few pixels along the silhouette may differ)
  EXPECT_EQ(Render(lined).rgba, with_lines.rgba);
  auto mesh = std::make_shared<TriangleMesh>(cube_);
  lined.items[0].frame_mesh = mesh;
  lined.items[0].mesh = mesh.get();
  const Image frame_lined = Render(lined);
  int line_pixels = 0, differing = 0;
  for (int py = 0; py < kH; ++py) {
    for (int px = 0; px < kW; ++px) {
      line_pixels += Luma(plain.Pixel(px, py)) - Luma(frame_lined.Pixel(px, py)) > 64.0f ? 1 : 0;
      differing += MaxChannelDifference(frame_lined.Pixel(px, py), with_lines.Pixel(px, py)) > 48 ? 1 : 0;
    }
  }
  EXPECT_GE(line_pixels, darker);
  EXPECT_LE(differing, 8);
}

TEST_F(RendererTest, MultisamplingChangesOnlyEdges) {
  const Image single = Render(list_, 1);
  const Image multi = Render(list_, 4);
  int changed = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      // the single-sample 3x3 neighbourhood's range, per channel
      int low[3] = {255, 255, 255};
      int high[3] = {0, 0, 0};
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const std::uint8_t* n =
              single.Pixel(std::clamp(x + dx, 0, kW - 1), std::clamp(y + dy, 0, kH - 1));
          for (int k = 0; k < 3; ++k) {
            low[k] = std::min(low[k], int{n[k]});
            high[k] = std::max(high[k], int{n[k]});
          }
        }
      }
      const int step = std::max({high[0] - low[0], high[1] - low[1], high[2] - low[2]});
      const int change = MaxChannelDifference(single.Pixel(x, y), multi.Pixel(x, y));
      if (change > 1) ++changed;
      // away from edges (a flat neighbourhood) nothing changes; at an edge the pixel becomes a
      // blend of what surrounds it (2 of slack: averaging sRGB bytes is not exactly linear)
      if (step <= 2) {
        EXPECT_LE(change, 1) << "pixel " << x << "," << y << " changed away from any edge";
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(multi.Pixel(x, y)[k], low[k] - 2) << "pixel " << x << "," << y;
        EXPECT_LE(multi.Pixel(x, y)[k], high[k] + 2) << "pixel " << x << "," << y;
      }
    }
  }
  EXPECT_GT(changed, 10);           // the silhouette was anti-aliased
  EXPECT_LT(changed, kW * kH / 4);  // but the faces and background were not touched
}

TEST(RendererGl, DescriptionNamesTheDriver) {
  Renderer renderer(RenderOptions{kW, kH, 1});
  const std::string text = renderer.Description();
  EXPECT_TRUE(text.find("llvmpipe") != std::string::npos || text.find("Mesa") != std::string::npos)
      << text;
  EXPECT_NE(text.find("; "), std::string::npos) << text;
}

TEST(RendererGl, SizeOutOfRangeIsAnInputError) {
  for (const RenderOptions& bad : {RenderOptions{15, 48, 1}, RenderOptions{64, 8193, 1}}) {
    try {
      Renderer renderer(bad);
      FAIL() << "no error for " << bad.width << "x" << bad.height;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "error: --size " + std::to_string(bad.width) + "x" +
                                           std::to_string(bad.height) +
                                           ": width and height must be within 16..8192");
    }
  }
}

TEST(RendererGl, SampleCountOutOfRangeIsAnInputError) {
  for (int msaa : {0, 17}) {
    try {
      Renderer renderer(RenderOptions{kW, kH, msaa});
      FAIL() << "no error for msaa " << msaa;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "error: --msaa " + std::to_string(msaa) + ": must be within 1..16");
    }
  }
}

TEST(RendererGl, LargeSampleCountsAreClampedNotRefused) {
  std::vector<std::string> warnings;
  ScopedWarningSink sink([&](const std::string& line) { warnings.push_back(line); });
  Renderer renderer(RenderOptions{kW, kH, 16});
  // llvmpipe has 4 (GL_MAX_SAMPLES); whatever it has, the fallback is said once, with the count
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("warning: msaa 16: this OpenGL context supports at most ", 0), 0u) << warnings[0];
  const std::string most = warnings[0].substr(warnings[0].rfind(' ') + 1);
  EXPECT_NE(warnings[0].find("samples a pixel; drawing with " + most), std::string::npos) << warnings[0];
  EXPECT_EQ(renderer.Render(DrawList{}).rgba,
            Renderer(RenderOptions{kW, kH, std::stoi(most)}).Render(DrawList{}).rgba);
  EXPECT_EQ(warnings.size(), 1u);  // a supported count says nothing
}

TEST_F(RendererTest, BadMeshIsAnInputErrorNamingIt) {
  cube_.indices[5] = 999;
  Renderer renderer(RenderOptions{kW, kH, 1});
  try {
    renderer.Render(list_);
    FAIL() << "no error for a bad index";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "error: mesh 'cube': index 999 out of range (24 vertices)");
  }
}

TEST(RendererGl, AllShadersAreEmbedded) {
  for (const char* path :
       {"shaders/common.glsl", "shaders/mesh.vert", "shaders/mesh.frag", "shaders/background.vert",
        "shaders/background.frag", "shaders/shadow.vert", "shaders/shadow.frag", "shaders/line.vert",
        "shaders/line.frag", "shaders/ao.frag", "shaders/ao_blur.frag", "shaders/oit_composite.frag"}) {
    const char* text = FindEmbeddedShader(path);
    ASSERT_NE(text, nullptr) << path;
    const std::string source = text;
    EXPECT_NE(source.rfind("#version", 0), 0u) << path;
    EXPECT_EQ(source.find("\n#version"), std::string::npos) << path;
  }
  EXPECT_EQ(FindEmbeddedShader("shaders/missing.frag"), nullptr);
}

TEST(RendererGl, ShaderCompileErrorNamesFileAndLine) {
  Renderer renderer(RenderOptions{kW, kH, 1});  // makes a context current
  const ShaderFile common{"shaders/common.glsl", FindEmbeddedShader("shaders/common.glsl")};
  const ShaderFile vertex{"shaders/background.vert", FindEmbeddedShader("shaders/background.vert")};
  const ShaderFile broken{
      "shaders/broken.frag",
      "// line 1\nout vec4 o_color;\nvoid main() {\n  o_color = undeclared;\n}\n"};
  try {
    ShaderProgram program(common, vertex, broken);
    FAIL() << "no error for a broken shader";
  } catch (const SystemError& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("shaders/broken.frag:4: error: ", 0), 0u) << text;
    EXPECT_NE(text.find("undeclared"), std::string::npos) << text;
  }
  // an error in the common file is blamed on the common file
  // (no final newline: the loader adds it, so the stage's lines still count from 1)
  const ShaderFile broken_common{"shaders/common.glsl", "float Ok() { return 1.0; }\nbad line;"};
  try {
    ShaderProgram program(broken_common, vertex, broken);
    FAIL() << "no error for a broken common file";
  } catch (const SystemError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("shaders/common.glsl:2: error: ", 0), 0u) << e.what();
  }
}

TEST(RendererGl, ShaderLogRewrite) {
  // line 1 is "#version", lines 2..11 the 10-line common file, then the stage's file
  EXPECT_EQ(
      RewriteShaderLog("0:23(5): error: `x' undeclared\n0:4(1): warning: w\nplain",
                       "shaders/common.glsl", 10, "shaders/mesh.frag"),
      "shaders/mesh.frag:12: error: `x' undeclared\nshaders/common.glsl:3: warning: w\nplain");
  // any number of files (common, an include, the stage's file): each line to its own file
  EXPECT_EQ(RewriteShaderLog("0:11(1): error: a\n0:12(2): error: b\n0:30(3): error: c\n0:1(1): error: d",
                             {{"shaders/common.glsl", 10}, {"shaders/lighting.glsl", 1}, {"shaders/deferred.frag", 40}}),
            "shaders/common.glsl:10: error: a\nshaders/lighting.glsl:1: error: b\nshaders/deferred.frag:18: error: c\n"
            "<prelude>:1: error: d");
}

}  // namespace
}  // namespace unfurl
