// The GL backends: an EGL context and its description, OSMesa and EGL drawing the same pixels,
// renderers of both backends alive at once, and the messages of a library that cannot be loaded.
// EGL tests skip, saying why, where libEGL.so.1 cannot be opened (fail, where CI is set).
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "render/gl_context.h"
#include "render/renderer.h"
#include "render/test_meshes.h"
#include "tool_check.h"

namespace unfurl {
namespace {

using testing::Cube;

// empty when libEGL.so.1 loads, else dlerror's reason
std::string EglMissing() {
  if (dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL) != nullptr) return "";
  const char* reason = dlerror();
  return reason != nullptr ? reason : "libEGL.so.1 cannot be loaded";
}

#define SKIP_WITHOUT_EGL()                                                 \
  do {                                                                     \
    const std::string missing = EglMissing();                              \
    UNFURL_REQUIRE(missing.empty(), "no EGL on this machine: " + missing,  \
                   UNFURL_DEBIAN("libegl1 libegl-mesa0 libgl1-mesa-dri")); \
  } while (false)

bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// Mesa's surfaceless platform takes a GPU's render node when one exists, else llvmpipe
bool HasRenderNode() {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/dri", error)) {
    if (entry.path().filename().string().rfind("renderD", 0) == 0) return true;
  }
  return false;
}


constexpr int kW = 64;
constexpr int kH = 48;

// A lit, shadowed cube over the gradient, a translucent one in front, and feature lines:
// every pass the renderer has.
class BackendTest : public ::testing::Test {
 protected:
  BackendTest() : cube_(Cube(100.0f)) {
    list_.camera.p_WEye = {600, -1200, 500};
    list_.camera.p_WTarget = {0, 0, 0};
    list_.camera.near_mm = 10;
    list_.camera.far_mm = 10000;
    DirectionalLight key;
    key.direction_W = Eigen::Vector3f(1.0f, 0.3f, 0.6f).normalized();
    list_.lights.push_back(key);
    DrawItem item;
    item.mesh = &cube_;
    list_.items.push_back(item);
    list_.feature_lines = true;
    DrawItem glass;
    glass.mesh = &cube_;
    glass.X_WM.translation() = Eigen::Vector3d(60, -250, 40);
    glass.material.opacity = 0.4f;
    list_.items.push_back(glass);
  }

  static RenderOptions Options(GlBackend backend, int msaa) {
    RenderOptions options{kW, kH, msaa};
    options.backend = backend;
    return options;
  }

  TriangleMesh cube_;
  DrawList list_;
};

TEST(EglContextGl, CreatesA45CoreContextAndNamesItsPlatform) {
  SKIP_WITHOUT_EGL();
  const std::unique_ptr<GlContext> context = GlContext::Create(GlBackend::kEgl);
  const std::string text = context->Description();
  EXPECT_NE(text.find("; 4.5 (Core Profile)"), std::string::npos) << text;
  EXPECT_TRUE(EndsWith(text, "; EGL surfaceless") || text.find("; EGL device ") != std::string::npos)
      << text;
  if (!HasRenderNode()) {
    EXPECT_EQ(text.rfind("llvmpipe", 0), 0u) << text;
  }
}

TEST(OsMesaContextGl, DescriptionEndsWithTheBackend) {
  const std::unique_ptr<GlContext> context = GlContext::Create(GlBackend::kOsMesa);
  EXPECT_TRUE(EndsWith(context->Description(), "; OSMesa")) << context->Description();
  EXPECT_EQ(context->Description().rfind("llvmpipe", 0), 0u) << context->Description();
}

// Both backends are Mesa 22.3.6's llvmpipe here, compiling the same shaders from the same
// calls: the pictures are expected to be the same bytes (measured: identical, with and without
// MSAA). A Mesa where they differ at all deserves a look, so no tolerance is granted.
TEST_F(BackendTest, OsMesaAndEglDrawTheSameBytes) {
  SKIP_WITHOUT_EGL();
  for (int msaa : {1, 4}) {
    const Image osmesa = Renderer(Options(GlBackend::kOsMesa, msaa)).Render(list_);
    Renderer egl_renderer(Options(GlBackend::kEgl, msaa));
    if (egl_renderer.Description().rfind("llvmpipe", 0) != 0) {
      GTEST_SKIP() << "EGL reaches " << egl_renderer.Description() << ", not llvmpipe";
    }
    const Image egl = egl_renderer.Render(list_);
    ASSERT_EQ(osmesa.rgba.size(), egl.rgba.size());
    int differing = 0, worst = 0;
    for (std::size_t i = 0; i < egl.rgba.size(); ++i) {
      const int d = std::abs(int{osmesa.rgba[i]} - int{egl.rgba[i]});
      differing += d != 0;
      worst = std::max(worst, d);
    }
    EXPECT_EQ(differing, 0) << "msaa " << msaa << ": worst channel difference " << worst;
  }
}

// The GL function pointers are process-wide: each renderer points them at its own context when
// it draws, so two renderers on different libraries may live and draw in turn.
TEST_F(BackendTest, RenderersOfBothBackendsDrawInTurn) {
  SKIP_WITHOUT_EGL();
  Renderer osmesa(Options(GlBackend::kOsMesa, 4));
  Renderer egl(Options(GlBackend::kEgl, 4));
  const Image a = osmesa.Render(list_);
  const Image b = egl.Render(list_);
  EXPECT_EQ(osmesa.Render(list_).rgba, a.rgba);
  EXPECT_EQ(egl.Render(list_).rgba, b.rgba);
  // one gone, the other still draws
  {
    Renderer short_lived(Options(GlBackend::kEgl, 1));
    short_lived.Render(list_);
  }
  EXPECT_EQ(osmesa.Render(list_).rgba, a.rgba);
}

TEST(GlLibraryGl, ALibraryThatCannotBeLoadedIsASystemErrorNamingIt) {
  try {
    OpenLibrary("OSMesa", "libunfurl_no_such_library.so.8", "try --gl egl");
    FAIL() << "no error for a missing library";
  } catch (const SystemError& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("OSMesa: error: cannot load libunfurl_no_such_library.so.8 (", 0), 0u)
        << text;
    EXPECT_NE(text.find("No such file"), std::string::npos) << text;  // dlerror's reason
    EXPECT_TRUE(EndsWith(text, "); try --gl egl")) << text;
  }
}

TEST(GlLibraryGl, AMissingSymbolIsASystemErrorNamingIt) {
  SKIP_WITHOUT_EGL();
  void* library = OpenLibrary("EGL", "libEGL.so.1", "try --gl osmesa");
  EXPECT_EQ(OpenLibrary("EGL", "libEGL.so.1", "try --gl osmesa"), library);  // opened once
  try {
    LibrarySymbol("EGL", library, "libEGL.so.1", "eglNoSuchFunction");
    FAIL() << "no error for a missing symbol";
  } catch (const SystemError& e) {
    EXPECT_STREQ(e.what(), "EGL: error: libEGL.so.1 has no eglNoSuchFunction");
  }
}

TEST(GlBackendGl, NamesRoundTrip) {
  for (GlBackend backend : {GlBackend::kOsMesa, GlBackend::kEgl}) {
    EXPECT_EQ(ParseGlBackend(GlBackendName(backend)), backend);
  }
  EXPECT_FALSE(ParseGlBackend("vulkan").has_value());
  EXPECT_FALSE(ParseGlBackend("EGL").has_value());  // spelled as --gl documents it
}

}  // namespace
}  // namespace unfurl
