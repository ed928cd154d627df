// A single output file a user names (solve --csv, diff --diff-image, assets --out's files) that is
// a device, a FIFO, a link, a folder or `-`: written through, followed, or refused, never replaced.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "app/run_unfurl.h"
#include "output/tiny_disk.h"

namespace unfurl {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::RunUnfurl;
using testing::ScratchDir;

const char kScene[] = "scenes/six_bar_linkage.toml";

std::string Solve(const std::string& csv) { return std::string("solve ") + kScene + " --csv '" + csv + "'"; }

// the CSV as solve prints it with no --csv
const std::string& ExpectedCsv() {
  static const std::string csv = [] {
    const testing::RunResult r = RunUnfurl(std::string("solve ") + kScene);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  }();
  return csv;
}

TEST(SpecialFilesCliTest, ACharacterDeviceIsWrittenThroughNotReplaced) {
  const fs::path dir = ScratchDir("special_chr");
  ASSERT_EQ(::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "mknod needs root";
  const testing::RunResult r = RunUnfurl(Solve((dir / "null").string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(dir / "null")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(SpecialFilesCliTest, ADeviceThatIsFullIsAMachineFailure) {
  // a private copy of /dev/full: every write ENOSPC, which is exit 3, and the node stays
  const fs::path dir = ScratchDir("special_full_device");
  ASSERT_EQ(::mknod((dir / "full").c_str(), S_IFCHR | 0666, makedev(1, 7)), 0) << "mknod needs root";
  const testing::RunResult r = RunUnfurl(Solve((dir / "full").string()));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, (dir / "full").string() + ": error: No space left on device\n");
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(dir / "full")));
}

TEST(SpecialFilesCliTest, AFifoWithAReaderGetsTheCsv) {
  const fs::path dir = ScratchDir("special_fifo");
  const fs::path fifo = dir / "csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // the reader never blocks: it is open (non-blocking) before unfurl starts, and reads until
  // unfurl has exited and the FIFO is drained (so a writer that replaced the FIFO leaves it with
  // nothing, not hanging)
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  std::atomic<bool> finished{false};
  std::string got;
  std::thread reader([&] {
    char buffer[65536];
    for (;;) {
      const bool done = finished.load();
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n > 0) {
        got.append(buffer, static_cast<std::size_t>(n));
        continue;
      }
      if (done) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::close(fd);
  });
  const testing::RunResult r = RunUnfurl(Solve(fifo.string()));
  finished = true;
  reader.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, fifo.string() + ": 161 samples\n");
  EXPECT_EQ(got, ExpectedCsv());
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

TEST(SpecialFilesCliTest, AFifoWithNoReaderIsBadInputAtOnce) {
  const fs::path dir = ScratchDir("special_fifo_alone");
  const fs::path fifo = dir / "csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // a hang here would be the ctest timeout; the message comes at once
  const testing::RunResult r = RunUnfurl(Solve(fifo.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, fifo.string() + ": error: a FIFO with no reader (start the process that reads it first)\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

TEST(SpecialFilesCliTest, DashAndOwnDescriptorsAreStandardOutput) {
  const fs::path dir = ScratchDir("special_stdout");
  const testing::RunResult dash = RunUnfurl(Solve("-"));
  fs::remove(fs::path(UNFURL_SOURCE_DIR) / "-");  // what a writer that took '-' for a name leaves
  EXPECT_EQ(dash.exit_code, 0) << dash.err;
  EXPECT_EQ(dash.out, ExpectedCsv());
  // a private link to this process's descriptor 1, as /dev/stdout is (the real /dev is not touched)
  fs::create_symlink("/proc/self/fd/1", dir / "stdout");
  const testing::RunResult link = RunUnfurl(Solve((dir / "stdout").string()));
  EXPECT_EQ(link.exit_code, 0) << link.err;
  EXPECT_EQ(link.out, ExpectedCsv());
  EXPECT_TRUE(fs::is_symlink(dir / "stdout"));
}

TEST(SpecialFilesCliTest, ALinkToAFileIsFollowedAndStaysALink) {
  const fs::path dir = ScratchDir("special_link");
  fs::create_directories(dir / "real");
  testing::WriteText(dir / "real" / "data.csv", "old\n");
  fs::create_symlink("real/data.csv", dir / "link.csv");
  const testing::RunResult r = RunUnfurl(Solve((dir / "link.csv").string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(fs::read_symlink(dir / "link.csv"), "real/data.csv");
  EXPECT_EQ(ReadText(dir / "real" / "data.csv"), ExpectedCsv());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "real"), fs::directory_iterator()), 1);
}

TEST(SpecialFilesCliTest, LinksThatLeadNowhereUsableAreBadInput) {
  const fs::path dir = ScratchDir("special_bad_links");
  fs::create_symlink("nowhere.csv", dir / "dangling.csv");
  fs::create_symlink("loop_b", dir / "loop_a");
  fs::create_symlink("loop_a", dir / "loop_b");
  fs::create_directories(dir / "folder");
  fs::create_symlink("folder", dir / "to_folder");
  const struct {
    std::string name, message;
  } cases[] = {
      {"dangling.csv", "a symbolic link to 'nowhere.csv', which does not exist"},
      {"loop_a", "a symbolic link that loops (too many levels of symbolic links)"},
      {"to_folder", "a symbolic link to a folder: unfurl writes a regular file, a character device or a FIFO"},
      {"folder", "a folder: unfurl writes a regular file, a character device or a FIFO"},
  };
  for (const auto& c : cases) {
    const std::string path = (dir / c.name).string();
    const testing::RunResult r = RunUnfurl(Solve(path));
    EXPECT_EQ(r.exit_code, 2) << c.name;
    EXPECT_EQ(r.err, path + ": error: " + c.message + "\n");
  }
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.csv"));
  EXPECT_FALSE(fs::exists(dir / "nowhere.csv"));
  EXPECT_TRUE(fs::is_symlink(dir / "to_folder"));
  EXPECT_TRUE(fs::is_empty(dir / "folder"));
}

TEST(SpecialFilesCliTest, ABlockDeviceIsRefused) {
  // major 60 is reserved for local and experimental use: no driver, so a regression cannot write a disk
  const fs::path dir = ScratchDir("special_blk");
  ASSERT_EQ(::mknod((dir / "disk").c_str(), S_IFBLK | 0600, makedev(60, 0)), 0) << "mknod needs root";
  const testing::RunResult r = RunUnfurl(Solve((dir / "disk").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "disk").string() +
                       ": error: a block device: unfurl writes a regular file, a character device or a FIFO\n");
  EXPECT_TRUE(fs::is_block_file(fs::symlink_status(dir / "disk")));
}

TEST(SpecialFilesCliTest, DiffImageToADeviceIsWrittenThrough) {
  const fs::path dir = ScratchDir("special_diff");
  ASSERT_EQ(::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "mknod needs root";
  const std::string png = "tests/golden/six_bar_linkage/deployed_iso.png";
  const testing::RunResult r = RunUnfurl("diff " + png + " " + png + " --diff-image '" + (dir / "null").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(dir / "null")));
}

TEST(SpecialFilesCliTest, DiffImageToDashIsThePngAloneOnStandardOutput) {
  const std::string png = "tests/golden/six_bar_linkage/deployed_iso.png";
  const testing::RunResult r = RunUnfurl("diff " + png + " " + png + " --diff-image -");
  fs::remove(fs::path(UNFURL_SOURCE_DIR) / "-");  // what a writer that took '-' for a name leaves
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0);
  EXPECT_EQ(r.out.find("PASS"), std::string::npos);
  const testing::RunResult json = RunUnfurl("diff " + png + " " + png + " --diff-image - --json");
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_EQ(json.err, "error: --diff-image - and --json would both go to standard output; write the image to a file\n");
  // another name of standard output is the same conflict (the JSON was lost, exit 0)
  const testing::RunResult named = RunUnfurl("diff " + png + " " + png + " --diff-image /dev/stdout --json");
  EXPECT_EQ(named.exit_code, 2);
  EXPECT_EQ(named.err,
            "error: --diff-image /dev/stdout and --json would both go to standard output; write the image to a file\n");
  EXPECT_EQ(named.out, "");
}

TEST(SpecialFilesCliTest, AFifoInsideAnOutputFolderIsNeverReplaced) {
  // assets --out writes files inside a folder: there nothing but a regular file is replaced
  const fs::path dir = ScratchDir("special_assets");
  ASSERT_EQ(::mkfifo((dir / "hub.glb").c_str(), 0644), 0);
  const testing::RunResult r = RunUnfurl("assets --out '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir / "hub.glb").string() + ": error: a FIFO is in the way: unfurl replaces only regular files\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "hub.glb")));
}

TEST(SpecialFilesCliTest, AFolderThatCannotBeMadeForWantOfSpaceIsExit3) {
  const fs::path dir = ScratchDir("special_full");
  testing::TinyDisk disk(dir / "disk", "size=64k,nr_inodes=8");
  if (!disk.mounted()) GTEST_SKIP() << disk.why;
  disk.Fill();
  const fs::path folder = dir / "disk" / "results";
  const testing::RunResult r = RunUnfurl(Solve((folder / "six_bar.csv").string()));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, folder.string() + ": error: cannot create output folder: No space left on device\n");
}

}  // namespace
}  // namespace unfurl
