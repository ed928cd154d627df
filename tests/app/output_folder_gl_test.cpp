// The output folder as the user's disk, from the command line: the stale sweep spares the user's
// files, the manifest matches the disk after a failure, the folder's lock, --resume refuses another
// render, `plot` into a render folder keeps the render's manifest, killed runs' temporaries swept.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "app/run_unfurl.h"
#include "output/file_writer.h"
#include "output/sha256.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunResult;
using testing::RunUnfurl;
using testing::ScratchDir;

// small and quick: one view, 6 frames at 160x90, no video
const char kRender[] = "render scenes/six_bar.toml --view iso --size 160x90 --frames 6 --msaa 1 --video none --quiet";

std::string HashOf(const fs::path& path) {
  const std::string text = ReadText(path);
  return Sha256Hex(std::vector<std::uint8_t>(text.begin(), text.end()));
}

// every entry of dir/manifest.json is on disk with its size and SHA-256; how many there are
std::size_t ExpectManifestMatchesDisk(const fs::path& dir) {
  const Manifest m = ReadManifest((dir / "manifest.json").string());
  for (const ManifestEntry& e : m.files) {
    EXPECT_TRUE(fs::is_regular_file(dir / e.path)) << e.path;
    EXPECT_EQ(fs::file_size(dir / e.path), e.bytes) << e.path;
    EXPECT_EQ(HashOf(dir / e.path), e.sha256) << e.path;
  }
  return m.files.size();
}

std::map<std::string, std::string> Listed(const fs::path& dir) {
  std::map<std::string, std::string> listed;
  for (const ManifestEntry& e : ReadManifest((dir / "manifest.json").string()).files) listed[e.path] = e.sha256;
  return listed;
}

// item 2: a render of view iso deletes its own stale frames, never a file of the user's
TEST(OutputFolderCliTest, TheStaleSweepSparesTheUsersFiles) {
  const fs::path dir = ScratchDir("of_stale");
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(dir / "frames" / "iso_holiday.jpg") << "a photo";
  std::ofstream(dir / "frames" / "side_notes.txt") << "notes";
  std::ofstream(dir / "frames" / "iso_00009.png") << "a file of that name no manifest lists";
  r = RunUnfurl("render scenes/six_bar.toml --view iso --size 160x90 --frames 4 --msaa 1 --video none --quiet --out " +
                dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "frames" / "iso_holiday.jpg"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "side_notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "iso_00009.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "iso_00003.png"));
  // frames 4 and 5 of the earlier, longer render: its manifest listed them
  EXPECT_FALSE(fs::exists(dir / "frames" / "iso_00004.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "iso_00005.png"));
  ExpectManifestMatchesDisk(dir);
  EXPECT_EQ(Listed(dir).count("frames/iso_00004.png"), 0u);
}

// item 4: the test holds the folder's lock as a running unfurl would
TEST(OutputFolderCliTest, ASecondRunIntoALockedFolderExits2NamingTheFolderAndTheProcess) {
  const fs::path dir = ScratchDir("of_locked");
  const fs::path shard = ScratchDir("of_locked_shard");
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + shard.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int fd = ::open((dir / ".unfurl.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid());
  ASSERT_EQ(::write(fd, (pid + "\n").data(), pid.size() + 1), static_cast<ssize_t>(pid.size() + 1));
  const std::string message =
      dir.string() + ": error: another unfurl (pid " + pid + ") is writing to this folder; wait for it to finish or choose another --out\n";
  for (const std::string& command : {std::string(kRender) + " --out " + dir.string(),
                                     std::string(kRender) + " --resume --out " + dir.string(),
                                     "plot scenes/six_bar.toml --out " + dir.string(),
                                     "assemble " + shard.string() + " --out " + dir.string()}) {
    r = RunUnfurl(command);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(r.err, message) << command;
    EXPECT_EQ(r.out, "") << command;
  }
  EXPECT_FALSE(fs::exists(dir / "manifest.json"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  ::close(fd);
  // released: the same command goes through, and leaves the lock file empty
  r = RunUnfurl(std::string(kRender) + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::file_size(dir / ".unfurl.lock"), 0u);
}

// --resume where manifest.json is a link (to a true manifest) or a FIFO: exit 2 naming it, never a
// crash on the manifest the folder did not read, never a wait on the FIFO
TEST(OutputFolderCliTest, ResumeRefusesAManifestThatIsNotARegularFile) {
  const fs::path dir = ScratchDir("of_resume_link");
  const fs::path real = dir / "real.json", manifest = dir / "out" / "manifest.json";
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::rename(manifest, real);
  fs::create_symlink(real, manifest);
  const std::string refused = manifest.string() + ": error: --resume: not a regular file, so not a manifest unfurl "
                                                  "wrote; start without --resume\n";
  r = RunUnfurl(std::string(kRender) + " --resume --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, refused);
  EXPECT_TRUE(fs::is_symlink(manifest));
  fs::remove(manifest);
  ASSERT_EQ(::mkfifo(manifest.c_str(), 0644), 0);
  r = RunUnfurl(std::string(kRender) + " --resume --out " + (dir / "out").string(), "timeout -s KILL 60");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, refused);
}

// item 5: --resume of a render whose options or inputs differ is refused, naming what differs
TEST(OutputFolderCliTest, ResumeRefusesADifferentRenderSayingWhatDiffers) {
  const fs::path dir = ScratchDir("of_resume");
  // a copy of the scene and its parts, so that a part's file can change
  fs::create_directories(dir / "scenes");
  fs::copy_file(fs::path(UNFURL_SOURCE_DIR) / "scenes/six_bar.toml", dir / "scenes/six_bar.toml");
  fs::create_directories(dir / "assets");
  for (const auto& entry : fs::directory_iterator(fs::path(UNFURL_SOURCE_DIR) / "assets")) {
    if (entry.path().extension() == ".glb") fs::copy_file(entry.path(), dir / "assets" / entry.path().filename());
  }
  const fs::path out = dir / "out";
  const std::string render = "render " + (dir / "scenes/six_bar.toml").string() +
                             " --view iso --size 160x90 --frames 6 --msaa 1 --video none --quiet --out " + out.string();
  RunResult r = RunUnfurl(render, "UNFURL_TEST_STOP_AFTER_FRAMES=2");
  ASSERT_EQ(r.exit_code, 130) << r.err;
  const std::string manifest = ReadText(out / "manifest.json");
  EXPECT_NE(manifest.find("\"png_level\": 1,"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"deviation\": false,"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"fxaa\": false,"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"views\": [\"iso\"],"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"status\": \"stopped\","), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"mesh_sha256\": {\"" + (dir / "assets/base_plate.glb").string() + "\": \"" +
                          HashOf(dir / "assets/base_plate.glb") + "\""),
            std::string::npos)
      << manifest;
  const std::string redraw = "; start without --resume to redraw\n";
  const std::pair<std::string, std::string> refused[] = {
      {" --png-level 6", "png_level was 1, now 6"},
      {" --deviation", "deviation was false, now true"},
      {" --view review", "views was [\"iso\"], now [\"review\"]"},
      {" --msaa 4", "msaa was 1, now 4"},  // the samples drawn: llvmpipe draws 2 as 4
      {" --fxaa", "fxaa was false, now true"},
  };
  for (const auto& [option, what] : refused) {
    r = RunUnfurl(render + " --resume" + option);
    EXPECT_EQ(r.exit_code, 2) << option;
    EXPECT_EQ(r.err, "error: --resume: " + out.string() + ": " + what + redraw) << option;
  }
  // a part's mesh file changed (another valid mesh in its place)
  const std::string old_hash = HashOf(dir / "assets/base_plate.glb");
  fs::copy_file(dir / "assets/hub.glb", dir / "assets/base_plate.glb", fs::copy_options::overwrite_existing);
  r = RunUnfurl(render + " --resume");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --resume: " + out.string() + ": the mesh file " + (dir / "assets/base_plate.glb").string() +
                       " has changed (sha256 was " + old_hash.substr(0, 12) + "..., now " +
                       HashOf(dir / "assets/base_plate.glb").substr(0, 12) + "...)" + redraw);
  // nothing was drawn or deleted by the refused runs
  EXPECT_TRUE(fs::exists(out / "frames" / "iso_00001.png"));
  EXPECT_FALSE(fs::exists(out / "frames" / "iso_00002.png"));
  ExpectManifestMatchesDisk(out);
}

// item 6: plot into a render folder adds its files and keeps the render's manifest as it was
TEST(OutputFolderCliTest, PlotIntoARenderFolderKeepsItsManifestAndRehashesNothing) {
  const fs::path dir = ScratchDir("of_plot");
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Manifest rendered = ReadManifest((dir / "manifest.json").string());
  const std::string frame_hash = Listed(dir).at("frames/iso_00001.png");
  const std::string good = ReadText(dir / "frames" / "iso_00001.png");
  std::ofstream(dir / "frames" / "iso_00001.png", std::ios::binary | std::ios::app) << "corruption";
  r = RunUnfurl("plot scenes/six_bar.toml --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Manifest plotted = ReadManifest((dir / "manifest.json").string());
  // the damaged frame keeps the hash it was written with: checking the manifest finds the damage
  EXPECT_EQ(Listed(dir).at("frames/iso_00001.png"), frame_hash);
  for (const char* key : {"scene_sha256", "mesh_sha256", "renderer", "size", "msaa", "png_level", "frames", "fps", "status"}) {
    EXPECT_EQ(plotted.Field(key), rendered.Field(key)) << key;
  }
  // --resume still takes the folder, and redraws the damaged frame alone
  r = RunUnfurl("render scenes/six_bar.toml --view iso --size 160x90 --frames 6 --msaa 1 --video none --resume --out " +
                dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("6/6 frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("5 already done"), std::string::npos) << r.err;
  EXPECT_EQ(ReadText(dir / "frames" / "iso_00001.png"), good);
  ExpectManifestMatchesDisk(dir);
}

// a part that stopped or failed is not assembled as if it were whole
TEST(OutputFolderCliTest, AssembleRefusesAPartThatDidNotFinish) {
  const fs::path dir = ScratchDir("of_assemble_unfinished");
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + (dir / "part").string(), "UNFURL_TEST_STOP_AFTER_FRAMES=2");
  ASSERT_EQ(r.exit_code, 130) << r.err;
  r = RunUnfurl("assemble " + (dir / "part").string() + " --out " + (dir / "merged").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "part" / "manifest.json").string() +
                       ": error: the render there did not finish (status \"stopped\"): finish it with --resume first\n");
  EXPECT_FALSE(fs::exists(dir / "merged"));
  // nor two parts whose PNGs were made at different levels
  for (const char* k : {"0", "1"}) {
    r = RunUnfurl(std::string(kRender) + " --shard " + k + "/2 --png-level " + (k[0] == '0' ? "1" : "6") + " --out " +
                  (dir / k).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  r = RunUnfurl("assemble " + (dir / "0").string() + " " + (dir / "1").string() + " --out " + (dir / "merged").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "1" / "manifest.json").string() + ": error: \"png_level\" is 6, " + (dir / "0").string() +
                       " has 1: not parts of one render\n");
}

// item 7: temporaries a kill left just before their rename are swept at the start of the next run
TEST(OutputFolderCliTest, KilledRunsTemporariesAreSweptAndNoUsersFile) {
  const fs::path dir = ScratchDir("of_temporaries");
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* temporary : {"manifest.json.tmp-123", "contact_sheet.png.tmp-123", "plots/x.svg.tmp-123",
                                "frames/iso_00002.png.tmp-77"}) {
    std::ofstream(dir / temporary) << "partial";
  }
  std::ofstream(dir / "notes.txt.tmp-123") << "the user's";
  r = RunUnfurl(std::string(kRender) + " --resume --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* temporary : {"manifest.json.tmp-123", "contact_sheet.png.tmp-123", "plots/x.svg.tmp-123",
                                "frames/iso_00002.png.tmp-77"}) {
    EXPECT_FALSE(fs::exists(dir / temporary)) << temporary;
  }
  EXPECT_TRUE(fs::exists(dir / "notes.txt.tmp-123"));
}

// item 3: a run that fails announces nothing on stdout and leaves a manifest true to the disk
TEST(OutputFolderCliTest, AFailedRunLeavesATrueManifestAndNoSummary) {
  const fs::path dir = ScratchDir("of_ffmpeg_fails");
  const RunResult r = RunUnfurl("render scenes/six_bar.toml --view iso --size 160x90 --frames 6 --msaa 1 --quiet --out " +
                                    dir.string(),
                                "UNFURL_FFMPEG=/bin/false");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.out, "");
  const Manifest m = ReadManifest((dir / "manifest.json").string());
  EXPECT_EQ(m.Field("status"), "\"failed\"");
  EXPECT_GT(ExpectManifestMatchesDisk(dir), 6u);
  EXPECT_EQ(Listed(dir).count("frames/iso_00005.png"), 1u);
}

// A small tmpfs: a disk that fills during a render. Mounted by the test (root only) and unmounted
// after it.
class FullDiskTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ScratchDir("of_full_disk");
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64m") != 0) {
      GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "): the full-disk test needs root";
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  // the tmpfs's size: what is on it now and `room_kib` more
  void Resize(long room_kib) {
    struct statvfs st {};
    ASSERT_EQ(::statvfs(dir_.c_str(), &st), 0);
    const long used_kib = static_cast<long>((st.f_blocks - st.f_bfree) * st.f_frsize / 1024);
    const std::string size = "size=" + std::to_string(used_kib + room_kib) + "k";
    ASSERT_EQ(::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT, size.c_str()), 0) << std::strerror(errno);
  }
  fs::path dir_;
  bool mounted_ = false;
};

TEST_F(FullDiskTest, TheManifestMatchesTheDiskAfterTheDiskFillsAndResumeKeepsWhatIsComplete) {
  const fs::path out = dir_ / "out";
  // an earlier, small render that fits
  RunResult r = RunUnfurl(std::string(kRender) + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // a larger one over it (frames of about 66 kB for 2 kB) fills the disk a few frames in
  Resize(240);
  const std::string large = "render scenes/six_bar.toml --view iso --size 640x360 --frames 12 --msaa 1 --video none --quiet --out " +
                            out.string();
  r = RunUnfurl(large);
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(": error: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  const Manifest failed = ReadManifest((out / "manifest.json").string());
  EXPECT_EQ(failed.Field("size"), "\"640x360\"");
  EXPECT_EQ(failed.Field("status"), "\"failed\"");
  ExpectManifestMatchesDisk(out);
  std::map<std::string, std::string> kept;
  for (const ManifestEntry& e : failed.files) {
    if (e.path.rfind("frames/", 0) == 0) kept[e.path] = e.sha256;
  }
  ASSERT_GT(kept.size(), 0u) << "no frame of the larger render was complete before the disk filled";
  ASSERT_LT(kept.size(), 12u) << "the disk did not fill: make the tmpfs smaller";
  // room again: --resume keeps every frame the failed run completed and draws the rest
  Resize(64 * 1024);
  r = RunUnfurl(large + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Listed(out).size(), ReadManifest((out / "manifest.json").string()).files.size());
  for (const auto& [path, hash] : kept) EXPECT_EQ(Listed(out).at(path), hash) << path;
  EXPECT_EQ(ReadManifest((out / "manifest.json").string()).Field("status"), "\"complete\"");
  ExpectManifestMatchesDisk(out);
}

}  // namespace
}  // namespace unfurl
