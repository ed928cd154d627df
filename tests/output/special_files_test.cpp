// What the writers do with what is already at a path: regular files are replaced atomically, never
// a FIFO, device, folder or link inside an output folder; a full disk is a machine failure.
#include <sys/socket.h>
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
  testing::TinyFullDisk disk(dir / "disk");
  if (!disk.mounted()) GTEST_SKIP() << disk.why;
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
