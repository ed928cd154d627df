// What the writers do with what is already at a path: regular files are replaced atomically, never
// a FIFO, device, folder or link inside an output folder; a full disk is a machine failure.
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "app/run_unfurl.h"
#include "core/error.h"
#include "output/file_writer.h"
#include "output/tiny_disk.h"

// fsync seen by the writer: this definition in the test program takes the place of the C
// library's for the statically linked unfurl_output. It records, for each call, whether the
// descriptor is a folder and whether the file being written already has its final name, and can
// be made to fail.
namespace {
std::string g_watched;      // the final path to watch ("" : pass through, record nothing)
int g_fail_with = 0;        // an errno to fail every fsync with, 0 for none
std::string g_calls;        // per call: 'F' a file, 'D' a folder, then '+' if g_watched existed
}  // namespace

extern "C" int fsync(int fd) {
  if (!g_watched.empty()) {
    struct stat st;
    g_calls += ::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode) ? 'D' : 'F';
    g_calls += ::access(g_watched.c_str(), F_OK) == 0 ? "+" : "-";
  }
  if (g_fail_with != 0) {
    errno = g_fail_with;
    return -1;
  }
  return static_cast<int>(::syscall(SYS_fsync, fd));
}

namespace unfurl {
namespace {

namespace fs = std::filesystem;

using testing::ReadText;

fs::path Scratch(const std::string& name) { return testing::ScratchDir("special_files/" + name); }

std::size_t Count(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// the message WriteFileAtomically throws for `path`, "" when it writes
std::string WriteError(const fs::path& path) {
  try {
    WriteFileAtomically(path.string(), {'n', 'e', 'w'});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SpecialFilesTest, ReplacesARegularFileWhollyAndLeavesNoTemporary) {
  // the bytes are fsync'ed before the rename and the folder after it; a power cut cannot be
  // simulated here, so this checks what can be seen: the whole file and nothing else
  const fs::path dir = Scratch("regular");
  std::ofstream(dir / "a.bin") << "old contents, longer than the new";
  const std::vector<std::uint8_t> bytes(1 << 20, 0x5a);
  WriteFileAtomically((dir / "a.bin").string(), bytes);
  EXPECT_EQ(ReadText(dir / "a.bin"), std::string(bytes.begin(), bytes.end()));
  EXPECT_EQ(Count(dir), 1u);
}

TEST(SpecialFilesTest, TheFileIsSyncedBeforeTheRenameAndItsFolderAfter) {
  // a power cut cannot be made here; what makes the file survive one can be seen: the data
  // fsync'ed while it has only its temporary name, then the folder with the new name in it
  const fs::path dir = Scratch("fsync_order");
  g_watched = (dir / "a.bin").string();
  g_calls.clear();
  WriteFileAtomically(g_watched, {1, 2, 3});
  const std::string calls = g_calls;
  g_watched.clear();
  EXPECT_EQ(calls, "F-D+");
}

TEST(SpecialFilesTest, AnFsyncErrorIsAMachineFailureAndLeavesNothing) {
  const fs::path dir = Scratch("fsync_error");
  const std::string path = (dir / "a.bin").string();
  g_watched = path;
  g_fail_with = EIO;
  std::string message;
  try {
    WriteFileAtomically(path, {1, 2, 3});
  } catch (const SystemError& e) {
    message = e.what();
  }
  g_fail_with = 0;
  g_watched.clear();
  EXPECT_EQ(message, path + ": error: Input/output error");
  EXPECT_EQ(Count(dir), 0u);
}

TEST(SpecialFilesTest, ALeftoverTemporaryThatIsALinkIsNotWrittenThrough) {
  // "<path>.tmp-<pid>" left behind (or planted) as a link to another file: the old writer opened
  // it with O_TRUNC and wrote the bytes into the link's target
  const fs::path dir = Scratch("leftover");
  std::ofstream(dir / "victim") << "keep me";
  fs::create_symlink("victim", dir / ("a.bin.tmp-" + std::to_string(::getpid())));
  WriteFileAtomically((dir / "a.bin").string(), {'o', 'k'});
  EXPECT_EQ(ReadText(dir / "a.bin"), "ok");
  EXPECT_EQ(ReadText(dir / "victim"), "keep me");
  EXPECT_EQ(Count(dir), 2u);
}

TEST(SpecialFilesTest, AFifoInAnOutputFolderIsRefusedAndKept) {
  const fs::path dir = Scratch("fifo");
  ASSERT_EQ(::mkfifo((dir / "a.png").c_str(), 0644), 0);
  EXPECT_EQ(WriteError(dir / "a.png"),
            (dir / "a.png").string() + ": error: a FIFO is in the way: unfurl replaces only regular files");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "a.png")));
  EXPECT_EQ(Count(dir), 1u);
}

TEST(SpecialFilesTest, ADeviceInAnOutputFolderIsRefusedAndKept) {
  const fs::path dir = Scratch("device");
  ASSERT_EQ(::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "mknod needs root";
  EXPECT_EQ(WriteError(dir / "null"),
            (dir / "null").string() + ": error: a character device is in the way: unfurl replaces only regular files");
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(dir / "null")));
}

TEST(SpecialFilesTest, ALinkInAnOutputFolderIsRefusedAndItsTargetKept) {
  const fs::path dir = Scratch("link");
  std::ofstream(dir / "target") << "keep me";
  fs::create_symlink("target", dir / "a.png");
  EXPECT_EQ(WriteError(dir / "a.png"),
            (dir / "a.png").string() + ": error: a symbolic link is in the way: unfurl replaces only regular files");
  EXPECT_TRUE(fs::is_symlink(dir / "a.png"));
  EXPECT_EQ(ReadText(dir / "target"), "keep me");
}

TEST(SpecialFilesTest, AFolderOrASocketInTheWayIsNamed) {
  const fs::path dir = Scratch("folder");
  fs::create_directory(dir / "a.png");
  EXPECT_EQ(WriteError(dir / "a.png"),
            (dir / "a.png").string() + ": error: a folder is in the way: unfurl replaces only regular files");
  const int sock = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string socket_path = (dir / "s.png").string();
  ASSERT_LT(socket_path.size(), sizeof(address.sun_path));
  std::strcpy(address.sun_path, socket_path.c_str());
  ASSERT_EQ(::bind(sock, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(WriteError(socket_path), socket_path + ": error: a socket is in the way: unfurl replaces only regular files");
  ::close(sock);
  EXPECT_TRUE(fs::is_socket(fs::symlink_status(socket_path)));
}

TEST(SpecialFilesTest, OutputFolderRefusesAFifoAtAFramesName) {
  const fs::path dir = Scratch("folder_fifo");
  fs::create_directories(dir / "frames");
  ASSERT_EQ(::mkfifo((dir / "frames" / "iso_00000.png").c_str(), 0644), 0);
  OutputFolder out(dir.string());
  try {
    out.Write("frames/iso_00000.png", {1, 2, 3});
    FAIL() << "wrote over a FIFO";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "frames" / "iso_00000.png").string() +
                                         ": error: a FIFO is in the way: unfurl replaces only regular files");
  }
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "frames" / "iso_00000.png")));
  EXPECT_EQ(Count(dir / "frames"), 1u);
}

TEST(SpecialFilesTest, AFullDiskIsAMachineFailureForFilesAndFolders) {
  const fs::path dir = Scratch("full");
  testing::TinyDisk disk(dir / "disk", "size=64k,nr_inodes=8");
  if (!disk.mounted()) GTEST_SKIP() << disk.why;
  disk.Fill();
  const std::string file = (dir / "disk" / "a.bin").string();
  try {
    WriteFileAtomically(file, std::vector<std::uint8_t>(100, 7));
    FAIL() << "wrote on a full disk";
  } catch (const SystemError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": error: No space left on device");
  }
  EXPECT_FALSE(fs::exists(file));
  // mkdir failing for want of space is the machine's failure too (exit 3), not bad input
  const std::string folder = (dir / "disk" / "sub" / "deeper").string();
  try {
    CreateDirectories(folder);
    FAIL() << "made a folder on a full disk";
  } catch (const SystemError& e) {
    EXPECT_EQ(std::string(e.what()), folder + ": error: cannot create output folder: No space left on device");
  }
}

}  // namespace
}  // namespace unfurl
