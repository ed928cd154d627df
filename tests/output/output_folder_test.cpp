// The output folder as the user's disk: the stale sweep deletes only frames a manifest says unfurl
// wrote, the manifest matches the disk at every step, the lock, and the killed runs' temporaries.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "output/file_writer.h"
#include "output/sha256.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(UNFURL_BINARY_DIR) / "test_scratch" / ("output_folder_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::uint8_t> Bytes(const std::string& text) { return std::vector<std::uint8_t>(text.begin(), text.end()); }

void Put(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// every entry of dir/manifest.json is on disk with its size and SHA-256
void ExpectManifestMatchesDisk(const fs::path& dir) {
  const Manifest m = ReadManifest((dir / "manifest.json").string());
  for (const ManifestEntry& e : m.files) {
    ASSERT_TRUE(fs::is_regular_file(dir / e.path)) << e.path;
    const std::vector<std::uint8_t> bytes = ReadFileBytes((dir / e.path).string());
    EXPECT_EQ(bytes.size(), e.bytes) << e.path;
    EXPECT_EQ(Sha256Hex(bytes), e.sha256) << e.path;
  }
}

bool Lists(const fs::path& dir, const std::string& path) {
  for (const ManifestEntry& e : ReadManifest((dir / "manifest.json").string()).files) {
    if (e.path == path) return true;
  }
  return false;
}

TEST(OutputFolderTest, RemoveStaleDeletesOnlyTheViewsFramesAManifestListed) {
  const fs::path dir = Scratch("stale");
  {
    OutputFolder earlier(dir.string());
    for (int i = 0; i < 10; ++i) earlier.Write("frames/iso_0000" + std::to_string(i) + ".png", {1});
    earlier.Write("frames/iso_extra_00001.png", {2});  // another view, whose name starts with iso_
    earlier.WriteManifest({});
  }
  // the user's files beside them, one with a name like unfurl's that no manifest lists
  Put(dir / "frames" / "iso_holiday.jpg", "photo");
  Put(dir / "frames" / "side_notes.txt", "notes");
  Put(dir / "frames" / "iso_00011.png", "mine");
  Put(dir / "frames" / "iso_00012.png.bak", "mine");
  OutputFolder out(dir.string());
  for (int i = 0; i < 6; ++i) out.Write("frames/iso_0000" + std::to_string(i) + ".png", {3});
  out.RemoveStale("frames", "iso");
  out.WriteManifest({});
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(fs::exists(dir / "frames" / ("iso_0000" + std::to_string(i) + ".png")));
  for (int i = 6; i < 10; ++i) EXPECT_FALSE(fs::exists(dir / "frames" / ("iso_0000" + std::to_string(i) + ".png"))) << i;
  for (const char* kept : {"iso_holiday.jpg", "side_notes.txt", "iso_00011.png", "iso_00012.png.bak", "iso_extra_00001.png"}) {
    EXPECT_TRUE(fs::exists(dir / "frames" / kept)) << kept;
  }
  EXPECT_FALSE(Lists(dir, "frames/iso_00007.png"));
  EXPECT_TRUE(Lists(dir, "frames/iso_extra_00001.png"));
  ExpectManifestMatchesDisk(dir);
}

TEST(OutputFolderTest, BeginAndWriteTakeEntriesOutBeforeTheirFilesChange) {
  const fs::path dir = Scratch("begin");
  {
    OutputFolder earlier(dir.string());
    earlier.Write("frames/iso_00000.png", Bytes("old 0"));
    earlier.Write("frames/iso_00001.png", Bytes("old 1"));
    earlier.Write("plots/p.svg", Bytes("old plot"));
    earlier.WriteManifest({{"size", "\"160x90\""}});
  }
  OutputFolder out(dir.string());
  out.Begin({{"size", "\"1280x720\""}}, [](const std::string& path) { return path.rfind("frames/", 0) == 0; });
  // the frames this run may replace are out of the manifest, and known as unfurl's
  Manifest m = ReadManifest((dir / "manifest.json").string());
  EXPECT_EQ(m.Field("status"), "\"writing\"");
  EXPECT_EQ(m.Field("size"), "\"1280x720\"");
  EXPECT_EQ(m.Field("superseded"), "[\"frames/iso_00000.png\", \"frames/iso_00001.png\"]");
  ASSERT_EQ(m.files.size(), 1u);
  EXPECT_EQ(m.files[0].path, "plots/p.svg");
  out.Write("frames/iso_00000.png", Bytes("new 0"));
  // a file not announced to Begin: taken out of the manifest on disk before it is replaced
  out.Write("plots/p.svg", Bytes("new plot"));
  EXPECT_FALSE(Lists(dir, "plots/p.svg"));
  ExpectManifestMatchesDisk(dir);
  out.WriteManifest({{"size", "\"1280x720\""}}, "failed");
  m = ReadManifest((dir / "manifest.json").string());
  EXPECT_EQ(m.Field("status"), "\"failed\"");
  // frame 1 was not redrawn: on disk still, not vouched for
  EXPECT_EQ(m.Field("superseded"), "[\"frames/iso_00001.png\"]");
  ASSERT_EQ(m.files.size(), 2u);
  ExpectManifestMatchesDisk(dir);
}

// a command that adds files re-hashes only what it wrote: a file damaged since keeps its recorded
// hash, so that checking the manifest finds the damage (and --resume redraws it)
TEST(OutputFolderTest, EarlierEntriesKeepTheirRecordedHash) {
  const fs::path dir = Scratch("recorded");
  {
    OutputFolder render(dir.string());
    render.Write("frames/iso_00000.png", Bytes("frame"));
    render.WriteManifest({{"scene_sha256", "\"abc\""}});
  }
  std::ofstream(dir / "frames" / "iso_00000.png", std::ios::app) << "damage";
  OutputFolder plot(dir.string());
  plot.Write("plots/p.png", Bytes("plot"));
  plot.WriteManifest(plot.earlier()->fields);
  const Manifest m = ReadManifest((dir / "manifest.json").string());
  EXPECT_EQ(m.Field("scene_sha256"), "\"abc\"");
  ASSERT_EQ(m.files.size(), 2u);
  EXPECT_EQ(m.files[0].path, "frames/iso_00000.png");
  EXPECT_EQ(m.files[0].bytes, 5u);
  EXPECT_EQ(m.files[0].sha256, Sha256Hex(Bytes("frame")));
}

TEST(OutputFolderTest, ASecondWriterOfTheFolderIsRefusedNamingTheFirst) {
  const fs::path dir = Scratch("lock");
  OutputFolder first(dir.string());
  try {
    OutputFolder second(dir.string());
    FAIL() << "a second OutputFolder locked the folder";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": error: another unfurl (pid " + std::to_string(::getpid()) +
                                         ") is writing to this folder; wait for it to finish or choose another --out");
  }
  EXPECT_EQ(ReadFileBytes((dir / ".unfurl.lock").string()), Bytes(std::to_string(::getpid()) + "\n"));
}

TEST(OutputFolderTest, TheLockIsReleasedAndItsFileEmptied) {
  const fs::path dir = Scratch("unlock");
  { OutputFolder first(dir.string()); }
  { OutputFolder again(dir.string()); }
  EXPECT_EQ(fs::file_size(dir / ".unfurl.lock"), 0u);
}

TEST(OutputFolderTest, ALockFileThatIsNotARegularFileIsRefused) {
  const fs::path dir = Scratch("lock_fifo");
  ASSERT_EQ(::mkfifo((dir / ".unfurl.lock").c_str(), 0644), 0);
  try {
    OutputFolder out(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / ".unfurl.lock").string() + ": error: the folder's lock file is not a regular file");
  }
}

TEST(OutputFolderTest, TemporariesOfUnfurlsNamesAreSweptAndNothingElse) {
  const fs::path dir = Scratch("temporaries");
  {
    OutputFolder earlier(dir.string());
    earlier.Write("figures/my figure.png", Bytes("f"));
    earlier.WriteManifest({});
  }
  const char* swept[] = {"manifest.json.tmp-123", "contact_sheet.png.tmp-123", "plots/x.svg.tmp-123",
                         "plots/x.png.tmp-9",     "data/x.csv.tmp-1",           "frames/iso_00002.png.tmp-77",
                         "figures/stowed_iso.png.tmp-4", "video/iso.mp4.tmp-5",      "video/.video-123.mp4",
                         "video/.video-123.log"};
  const char* kept[] = {"notes.txt.tmp-123",     "manifest.json.tmp-abc", "manifest.json.tmp-",
                        "frames/holiday.jpg.tmp-1", "frames/iso_2.png.tmp-3", "plots/x.pdf.tmp-1",
                        "mine/x.svg.tmp-123",    "data/x.csv.tmp-1.bak", "video/.video-.mp4",
                        "video/.video-12.mov",   ".video-12.mp4"};
  for (const char* path : swept) Put(dir / path, "partial");
  for (const char* path : kept) Put(dir / path, "user's");
  // a symlink named like a temporary is never followed or removed
  fs::create_symlink(dir / "notes.txt.tmp-123", dir / "contact_sheet.png.tmp-8");
  OutputFolder out(dir.string());
  for (const char* path : swept) EXPECT_FALSE(fs::exists(dir / path)) << path;
  for (const char* path : kept) EXPECT_TRUE(fs::exists(dir / path)) << path;
  EXPECT_TRUE(fs::is_symlink(dir / "contact_sheet.png.tmp-8"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "my figure.png"));
}

TEST(OutputFolderTest, UnfurlOutputNames) {
  for (const char* yes : {"manifest.json", "contact_sheet.png", "frames/iso_00001.png", "frames/a_b_99999.png",
                          "figures/stowed_iso.png", "plots/a.svg", "plots/a.png", "data/a.csv", "video/iso.mp4",
                          "video/iso.gif", "contact_sheet_2.png", "contact_sheet_12.png"}) {
    EXPECT_TRUE(IsUnfurlOutputName(yes)) << yes;
  }
  for (const char* no : {"notes.txt", "frames/iso_1.png", "frames/_00001.png", "frames/iso_holiday.jpg", "figures/.png",
                         "figures/a/b.png", "plots/a.pdf", "video/a.avi", "other/a.png",
                         "contact_sheet_.png", "contact_sheet_x.png", "contact_sheet_2.jpg"}) {
    EXPECT_FALSE(IsUnfurlOutputName(no)) << no;
  }
  EXPECT_TRUE(IsFrameOf("iso_00012.png", "iso"));
  EXPECT_FALSE(IsFrameOf("iso_extra_00012.png", "iso"));
  EXPECT_FALSE(IsFrameOf("iso_0001a.png", "iso"));
}

}  // namespace
}  // namespace unfurl
