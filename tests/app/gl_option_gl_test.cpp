// `--gl osmesa|egl` on render and still: EGL writes the same picture as OSMesa, the manifest
// names the backend, and a bad value or a machine without the backend is a one-line error.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "app/run_unfurl.h"
#include "image/png.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;

#define SKIP_WITHOUT_EGL()                                                                         \
  do {                                                                                             \
    if (dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL) == nullptr) {                                 \
      const char* reason = dlerror();                                                              \
      UNFURL_MISSING(std::string("no EGL on this machine: ") + (reason != nullptr ? reason : "?"), \
                     UNFURL_DEBIAN("libegl1 libegl-mesa0 libgl1-mesa-dri"));                       \
    }                                                                                              \
  } while (false)

const char kStill[] = "still scenes/six_bar.toml --at 1 --size 96x64 --msaa 2 -o ";

TEST(GlOptionTest, StillThroughEglWritesThePictureOsMesaWrites) {
  SKIP_WITHOUT_EGL();
  const fs::path dir = ScratchDir("gl_still");
  const RunResult egl = RunUnfurl(kStill + (dir / "egl.png").string() + " --gl egl");
  ASSERT_EQ(egl.exit_code, 0) << egl.err;
  EXPECT_EQ(egl.err, "");
  const Image image = ReadPng((dir / "egl.png").string());
  EXPECT_EQ(image.width, 96);
  EXPECT_EQ(image.height, 64);
  // both are llvmpipe of the same Mesa here: the same bytes (gl_context_gl_test measures it)
  const RunResult osmesa = RunUnfurl(kStill + (dir / "osmesa.png").string() + " --gl osmesa");
  ASSERT_EQ(osmesa.exit_code, 0) << osmesa.err;
  EXPECT_EQ(ReadText(dir / "egl.png"), ReadText(dir / "osmesa.png"));
}

TEST(GlOptionTest, RenderManifestNamesTheBackend) {
  SKIP_WITHOUT_EGL();
  const fs::path dir = ScratchDir("gl_render");
  const RunResult r = RunUnfurl("render scenes/six_bar.toml --frames 1 --size 48x32 --msaa 1 --view iso --gl egl "
                                "--out " + (dir / "egl").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string manifest = ReadText(dir / "egl" / "manifest.json");
  EXPECT_NE(manifest.find("; EGL "), std::string::npos) << manifest;
  const RunResult d = RunUnfurl("render scenes/six_bar.toml --frames 1 --size 48x32 --msaa 1 --view iso "
                                "--out " + (dir / "default").string());
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(ReadText(dir / "default" / "manifest.json").find("; OSMesa\""), std::string::npos);
}

TEST(GlOptionTest, UnknownBackendIsBadInput) {
  const fs::path dir = ScratchDir("gl_bogus");
  const RunResult still = RunUnfurl(kStill + (dir / "a.png").string() + " --gl bogus");
  EXPECT_EQ(still.exit_code, 2);
  EXPECT_EQ(still.err, "error: --gl bogus: must be osmesa or egl\n");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  const RunResult render = RunUnfurl("render scenes/six_bar.toml --gl vulkan --out " + (dir / "out").string());
  EXPECT_EQ(render.exit_code, 2);
  EXPECT_EQ(render.err, "error: --gl vulkan: must be osmesa or egl\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// As with OSMesa, a machine whose EGL cannot give a 4.5 core context is exit 3 on one line,
// and a GALLIUM_DRIVER that Mesa cannot load is refused by EGL itself (no crash, unlike OSMesa).
TEST(GlOptionTest, NoEglContextExitsThree) {
  SKIP_WITHOUT_EGL();
  const fs::path dir = ScratchDir("gl_no_context");
  const RunResult r = RunUnfurl(kStill + (dir / "a.png").string() + " --gl egl", "MESA_GL_VERSION_OVERRIDE=3.3");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "EGL: error: cannot create an OpenGL 4.5 core context (EGL_BAD_MATCH)\n");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  const RunResult bad = RunUnfurl(kStill + (dir / "b.png").string() + " --gl egl", "GALLIUM_DRIVER=nonexistent");
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_EQ(bad.err.rfind("EGL: error: no display could be initialised (surfaceless: eglInitialize failed "
                          "(EGL_NOT_INITIALIZED)", 0), 0u) << bad.err;
  EXPECT_NE(bad.err.find(", with GALLIUM_DRIVER=nonexistent\n"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "b.png"));
}

}  // namespace
}  // namespace unfurl
