// Faults in the middle of a render (issue 14 items 8, 14, 15): a camera that fails on the GL thread
// while the writer thread still writes a frame is exit 2 with the view's scene line, not SIGSEGV
// (exit 139 before); a view whose picture is the background alone is warned about.
#include <gtest/gtest.h>

#include <string>

#include "app/run_unfurl.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

// a small scene's parts (plate, slider, rib from assets/), after its one view at line 1
std::string Parts(const std::string& extra_on_plate = "") {
  return R"(
[[part]]
name = "base plate"
file = ")" UNFURL_SOURCE_DIR R"(/assets/base_plate.glb"
body = "hub"
)" + extra_on_plate + R"(
[[part]]
name = "slider"
file = ")" UNFURL_SOURCE_DIR R"(/assets/slider.glb"
body = "slider"
[[part]]
name = "parabolic rib"
file = ")" UNFURL_SOURCE_DIR R"(/assets/rib.glb"
body = "rocker"
)";
}

int Lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// Keyframes that carry the eye straight through its target: at the middle frame it sits on it.
// check passes (the path is only known frame by frame); render used to throw on the GL thread,
// unwind past the figure buffer the writer thread was copying into, and die by SIGSEGV.
TEST(RenderFaultsGlTest, CameraThroughItsTargetIsExitTwoWithTheViewsLine) {
  const fs::path dir = ScratchDir("render_faults_through");
  const std::string scene = WriteText(dir / "through.toml", R"([[view]]
name = "through"
fov_deg = 120.0
[[view.keyframe]]
at = 0.0
position_mm = [2000.0, 0.0, 4000.0]
target_mm = [0.0, 0.0, 3000.0]
[[view.keyframe]]
at = 1.0
position_mm = [-2000.0, 0.0, 2000.0]
target_mm = [0.0, 0.0, 3000.0]
)" + Parts());
  EXPECT_EQ(RunUnfurl("check '" + scene + "'").exit_code, 0);
  // a large, slowly encoded frame 0, so that the writer is still at it when frame 1's camera fails
  // (the old code died by SIGSEGV there every time, exit 139)
  for (const char* depth : {"1", "0"}) {
    const RunResult r = RunUnfurl("render '" + scene + "' --out '" + (dir / "out").string() +
                                  "' --frames 3 --size 1280x720 --png-level 9 --video none --quiet --pipeline-depth " +
                                  depth);
    EXPECT_EQ(r.exit_code, 2) << depth << ": " << r.err;
    EXPECT_EQ(r.err, scene + ":1:1: error: view 'through': at t = 4.000 s its eye reaches its target, so it looks "
                             "nowhere\n")
        << depth;
  }
  // on the writer's own thread (depth 0) the first frame is whole on disk before the failure
  EXPECT_TRUE(fs::exists(dir / "out" / "frames" / "through_00000.png"));
}

// dolly_to = 1e300 took the eye to infinity (SIGSEGV the same way); whichever check meets it first
// (the scene's bounds or the camera's), it is exit 2, one line naming the scene
TEST(RenderFaultsGlTest, HugeDollyIsExitTwoNamingTheScene) {
  const fs::path dir = ScratchDir("render_faults_dolly");
  const std::string scene = WriteText(dir / "dolly.toml", "[[view]]\nname = \"iso\"\ndolly_to = 1e300\n" + Parts());
  const RunResult r =
      RunUnfurl("render '" + scene + "' --out '" + (dir / "out").string() + "' --frames 3 --size 160x90 --video none");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind(scene + ":", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(": error: "), std::string::npos) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
}

// a camera placed by hand 3 m above the antenna and looking further up: every part is behind it,
// and the picture is the background alone; the render goes on, with one warning a view (a part
// 1e30 mm away did the same, and is now refused where the scene is read: scene_bounds_test)
TEST(RenderFaultsGlTest, ViewThatDrawsNothingIsWarnedOnce) {
  const fs::path dir = ScratchDir("render_faults_blank");
  const std::string scene = WriteText(dir / "far.toml",
                                      "[[view]]\nname = \"iso\"\nposition_mm = [0.0, 0.0, 3000.0]\n"
                                      "target_mm = [0.0, 0.0, 6000.0]\nup = [0.0, 1.0, 0.0]\n" +
                                          Parts());
  const std::string warning =
      scene + ":1:1: warning: view 'iso' draws nothing at t = 0.000 s: the picture is the background alone (a part "
              "far from the others, or out of the camera's view?)\n";
  const RunResult r =
      RunUnfurl("render '" + scene + "' --out '" + (dir / "out").string() + "' --frames 3 --size 160x90 --video none --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, warning);
  const RunResult still = RunUnfurl("still '" + scene + "' --at 0 --size 160x90 -o '" + (dir / "far.png").string() + "'");
  EXPECT_EQ(still.exit_code, 0) << still.err;
  EXPECT_EQ(still.err, warning);
  // the same scene with the plate in place draws it, and says nothing
  const std::string near = WriteText(dir / "near.toml", "[[view]]\nname = \"iso\"\n" + Parts());
  const RunResult ok = RunUnfurl("still '" + near + "' --at 0 --size 160x90 -o '" + (dir / "near.png").string() + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
}

}  // namespace
}  // namespace unfurl
