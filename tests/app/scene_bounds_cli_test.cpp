// What `check` says ok to, `render` can draw: the scene's bounds (scene/scene_limits.h) through
// build/unfurl, exit code 2 and the message naming the file, the line and the limit; and the
// command line's numeric options accepting exactly what the scene's keys accept. No GL context needed.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <string>

#include "app/run_unfurl.h"

namespace unfurl {
namespace {

using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;
using testing::WriteText;

// a guard for the old code's failures (a scene read until memory runs out, a FIFO that waits for a
// writer): 2 GB of address space and a timeout only a hang exceeds
const char kGuard[] = "prlimit --as=2000000000 timeout 120";

TEST(SceneBoundsCliTest, ACharacterDeviceIsNotAScene) {
  const std::filesystem::path dir = ScratchDir("scene_bounds_zero");
  const std::string zero = (dir / "zero").string();
  ASSERT_EQ(::mknod(zero.c_str(), S_IFCHR | 0600, makedev(1, 5)), 0);  // a private /dev/zero
  const RunResult r = RunUnfurl("check '" + zero + "'", kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, zero + ": error: cannot open scene file: not a regular file (a device, FIFO or socket)\n");
}

TEST(SceneBoundsCliTest, AFifoIsNotASceneAndIsNotWaitedOn) {
  const std::filesystem::path dir = ScratchDir("scene_bounds_fifo");
  const std::string fifo = (dir / "scene.toml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const RunResult r = RunUnfurl("still '" + fifo + "' --at 1 -o " + (dir / "x.png").string(), kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, fifo + ": error: cannot open scene file: not a regular file (a device, FIFO or socket)\n");
}

TEST(SceneBoundsCliTest, ASceneOverFourMebibytesIsRefused) {
  const std::filesystem::path dir = ScratchDir("scene_bounds_big");
  const std::string scene = WriteText(dir / "big.toml", "# " + std::string(5 << 20, 'x') + "\n");
  const RunResult r = RunUnfurl("check '" + scene + "'", kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, scene + ": error: scene file is larger than 4 MiB; a scene is a few kB of text (meshes are "
                           "separate files)\n");
}

TEST(SceneBoundsCliTest, CheckRefusesWhatRenderWouldTripOn) {
  const std::filesystem::path dir = ScratchDir("scene_bounds_check");
  // a 250-character view name: the file names made from it are too long
  const std::string name = WriteText(dir / "name.toml", "[[view]]\nname = \"" + std::string(250, 'v') + "\"\n");
  RunResult r = RunUnfurl("check '" + name + "'", kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, name + ":2:8: error: 'name' is 250 characters long; at most 128 are allowed (it names files such "
                          "as frames/<name>_NNNNN.png)\n");
  // 190 views: a contact sheet taller than Cairo draws
  std::string views;
  for (int i = 0; i < 190; ++i) views += "[[view]]\nname = \"v" + std::to_string(i) + "\"\n";
  const std::string many = WriteText(dir / "many.toml", views);
  r = RunUnfurl("check '" + many + "'", kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, many + ":129:1: error: the scene has 190 [[view]] tables; at most 64 are allowed\n");
  // a dolly to 1e300 times the framed distance: near and far planes one number
  const std::string dolly = WriteText(dir / "dolly.toml", "[[view]]\nname = \"a\"\ndolly_to = 1e300\n");
  r = RunUnfurl("check '" + dolly + "'", kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, dolly + ":3:12: error: 'dolly_to' must be in [0.01, 100] (a multiple of the framed distance), got "
                           "1e+300\n");
  // a 100k-character pattern with a star: std::regex's recursion overflowed the stack
  const std::string pattern = WriteText(dir / "pattern.toml", "[[view]]\nname = \"a\"\n[[composite]]\nname = \"c\"\n"
                                                              "[[composite.plot]]\ny = [\"rib" +
                                                                  std::string(100000, 'x') + "*\"]\n");
  r = RunUnfurl("check '" + pattern + "'", kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, pattern + ":6:6: error: 'y' is 100004 characters long; at most 128 are allowed (a column of "
                             "`unfurl solve`, or a pattern with '*')\n");
}

TEST(SceneBoundsCliTest, MsaaOnTheCommandLineIsWhatTheSceneAccepts) {
  const std::filesystem::path dir = ScratchDir("scene_bounds_msaa");
  // 3 was taken and the manifest recorded 3 for 4's pixels; 16 was taken too
  RunResult r = RunUnfurl("still scenes/six_bar.toml --at 1 --msaa 3 --size 32x32 -o " + (dir / "x.png").string(),
                          kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --msaa: must be 1, 2, 4 or 8, got 3\n");
  r = RunUnfurl("render scenes/six_bar.toml --msaa 16 --size 32x32 --frames 1 --out " + (dir / "out").string(), kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --msaa: must be 1, 2, 4 or 8, got 16\n");
  r = RunUnfurl("still scenes/six_bar.toml --at 1 --msaa x -o " + (dir / "x.png").string(), kGuard);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --msaa: expected a whole number, got 'x'\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace unfurl
