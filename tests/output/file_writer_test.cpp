// Files appear whole or not at all; folders that cannot be made are bad input; the manifest.
#include "output/file_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "core/error.h"
#include "output/sha256.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(UNFURL_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(FileWriterTest, WritesWholeFileAndNoTemporary) {
  const fs::path dir = Scratch("whole");
  WriteFileAtomically((dir / "a.bin").string(), {1, 2, 3});
  EXPECT_EQ(Slurp(dir / "a.bin"), std::string("\x01\x02\x03"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(FileWriterTest, MissingFolderIsBadInputAndLeavesNothing) {
  const fs::path dir = Scratch("missing");
  const std::string path = (dir / "no" / "a.bin").string();
  try {
    WriteFileAtomically(path, {1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": error: cannot write file: No such file or directory");
  }
  EXPECT_FALSE(fs::exists(dir / "no"));
}

TEST(FileWriterTest, FolderBlockedByAFileCannotBeCreated) {
  const fs::path dir = Scratch("blocked");
  std::ofstream(dir / "file") << "x";
  const std::string wanted = (dir / "file" / "sub").string();
  try {
    CreateDirectories(wanted);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(wanted + ": error: cannot create output folder: ", 0), 0u)
        << e.what();
  }
}

// a full disk: special_files_test.cpp, on a tiny tmpfs

TEST(FileWriterTest, ManifestListsSortedFilesWithHashes) {
  const fs::path dir = Scratch("manifest");
  OutputFolder out(dir.string());
  out.Write("frames/b.png", {9, 9});
  out.Write("a.txt", {1});
  out.WriteManifest({{"unfurl", JsonString("0.1.0")}});
  const std::string manifest = Slurp(dir / "manifest.json");
  const std::string hash_a = Sha256Hex(std::vector<std::uint8_t>{1});
  EXPECT_NE(manifest.find("\"unfurl\": \"0.1.0\""), std::string::npos);
  const std::size_t pos_a = manifest.find("{\"path\": \"a.txt\", \"bytes\": 1, \"sha256\": \"" + hash_a + "\"}");
  const std::size_t pos_b = manifest.find("\"path\": \"frames/b.png\", \"bytes\": 2");
  ASSERT_NE(pos_a, std::string::npos) << manifest;
  ASSERT_NE(pos_b, std::string::npos) << manifest;
  EXPECT_LT(pos_a, pos_b);
}

TEST(FileWriterTest, RemoveStaleKeepsOnlyThisRunsFrames) {
  const fs::path dir = Scratch("stale");
  {
    // an earlier render wrote them
    OutputFolder earlier(dir.string());
    earlier.Write("frames/iso_00009.png", {'o', 'l', 'd'});
    earlier.Write("frames/top_00009.png", {'t'});
    earlier.WriteManifest({});
  }
  OutputFolder out(dir.string());
  out.Write("frames/iso_00000.png", {1});
  out.RemoveStale("frames", "iso");
  EXPECT_TRUE(fs::exists(dir / "frames" / "iso_00000.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "iso_00009.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "top_00009.png"));
}

TEST(FileWriterTest, JsonStringEscapes) {
  EXPECT_EQ(JsonString("a\"b\\c\n"), "\"a\\\"b\\\\c\\n\"");
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

TEST(FileWriterManifestTest, AManifestKeepsWhatAnEarlierCommandWrote) {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_scratch" / "merge";
  std::filesystem::remove_all(dir);
  {
    OutputFolder render(dir.string());
    render.Write("frames/a.png", {1, 2});
    render.Write("frames/gone.png", {3});
    render.WriteManifest({});
  }
  std::filesystem::remove(dir / "frames" / "gone.png");
  OutputFolder plot(dir.string());
  plot.Write("plots/p.png", {4, 5, 6});
  plot.WriteManifest({});
  std::ifstream in(dir / "manifest.json");
  const std::string manifest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(manifest.find("{\"path\": \"frames/a.png\", \"bytes\": 2, \"sha256\": \"" +
                          Sha256Hex(std::vector<std::uint8_t>{1, 2}) + "\"}"),
            std::string::npos)
      << manifest;
  EXPECT_NE(manifest.find("\"path\": \"plots/p.png\", \"bytes\": 3"), std::string::npos);
  EXPECT_EQ(manifest.find("gone.png"), std::string::npos);  // deleted since: no longer listed
}

// An entry's meta is written after its hash, read back by ReadManifest, and kept when a later
// command rewrites the manifest without touching that file.
TEST(FileWriterManifestTest, MetaRoundTripsAndSurvivesALaterCommand) {
  const fs::path dir = Scratch("manifest_meta");
  {
    OutputFolder render(dir.string());
    render.Write("frames/iso_00003.png", {7, 8, 9},
                 JsonFields({{"kind", JsonString("frame")}, {"view", JsonString("iso \"a\"")}, {"frame", "3"}}));
    render.WriteManifest({{"scene", JsonString("scenes/six_bar.toml")}, {"frames", "24"}});
  }
  Manifest m = ReadManifest((dir / "manifest.json").string());
  ASSERT_EQ(m.files.size(), 1u);
  EXPECT_EQ(m.files[0].path, "frames/iso_00003.png");
  EXPECT_EQ(m.files[0].bytes, 3u);
  EXPECT_EQ(m.files[0].sha256, Sha256Hex(std::vector<std::uint8_t>{7, 8, 9}));
  EXPECT_EQ(JsonStringField(m.files[0].meta, "view"), "iso \"a\"");
  EXPECT_EQ(JsonStringField(m.files[0].meta, "kind"), "frame");
  EXPECT_EQ(m.Field("frames"), "24");
  EXPECT_EQ(JsonStringField("{" + JsonFields(m.fields) + "}", "scene"), "scenes/six_bar.toml");
  {
    OutputFolder plot(dir.string());
    plot.Write("plots/p.png", {1});
    plot.WriteManifest({});
  }
  m = ReadManifest((dir / "manifest.json").string());
  ASSERT_EQ(m.files.size(), 2u);
  EXPECT_EQ(m.files[0].meta, JsonFields({{"kind", JsonString("frame")}, {"view", JsonString("iso \"a\"")}, {"frame", "3"}}));
}

TEST(FileWriterManifestTest, NotAManifestIsBadInputNamingTheLine) {
  const fs::path dir = Scratch("manifest_bad");
  std::ofstream(dir / "m.json") << "{\n  \"files\": [\n    {\"path\": \"a.png\", \"bytes\": 2}\n  ]\n}\n";
  try {
    ReadManifest((dir / "m.json").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "m.json").string() + ":3: error: not an unfurl manifest: a file entry needs path, bytes and sha256");
  }
  try {
    ReadManifest((dir / "none.json").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.json: error: cannot read manifest: No such file or directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace unfurl
