// Declared sizes against the file, estimated memory against the machine: refuses a mesh file whose
// header would have assimp allocate more than the file could hold or the machine could give.
#include "assets/mesh_precheck.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace unfurl {
namespace {

// what an import holds per triangle or element at its peak beyond the file's bytes: assimp's arrays,
// then ours, with the welding and normal generation's tables (peak resident memory of `unfurl check`
// on an 800000-triangle cylinder, less the program's own: 430 bytes a binary STL triangle, 234 a
// binary PLY element; rounded up)
constexpr std::uint64_t kBytesPerTriangle = 448;
constexpr std::uint64_t kBytesPerPlyElement = 240;
// a file of another format needs at least a few times its size
constexpr std::uint64_t kFileExpansion = 4;
// a PLY header must end within this many bytes
constexpr std::size_t kHeadBytes = 1 << 20;

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();

std::uint64_t SaturatingMul(std::uint64_t a, std::uint64_t b) {
  return a != 0 && b > kMax / a ? kMax : a * b;
}

std::uint64_t SaturatingAdd(std::uint64_t a, std::uint64_t b) { return b > kMax - a ? kMax : a + b; }

std::string FormatBytes(std::uint64_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 5) {
    value /= 1024.0;
    ++unit;
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

std::uint32_t LittleEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    value |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  }
  return value;
}

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

[[noreturn]] void Truncated(const SourceLoc& blame, const std::string& path, const std::string& declares,
                            const std::string& has) {
  throw InputError(blame, path + ": " + declares + " but the file has " + has + ": truncated or corrupt");
}

// assimp's test for an ASCII STL: "solid" first, and no byte above 127 in its first 500
bool LooksLikeAsciiStl(const std::string& head) {
  std::size_t at = 0;
  while (at < head.size() && std::isspace(static_cast<unsigned char>(head[at]))) ++at;
  if (head.compare(at, 5, "solid") != 0) return false;
  const std::size_t n = std::min<std::size_t>(head.size(), 500);
  return std::none_of(head.begin(), head.begin() + static_cast<std::ptrdiff_t>(n),
                      [](char c) { return static_cast<unsigned char>(c) > 127; });
}

// the memory an STL import needs, or a throw for a binary header that the file cannot hold
std::uint64_t StlNeeds(const std::string& path, const std::string& head, std::uint64_t file_bytes,
                       const SourceLoc& blame) {
  const bool ascii = LooksLikeAsciiStl(head);
  if (head.size() >= 84) {
    const std::uint64_t count = LittleEndian32(head, 80);
    const std::uint64_t declared = 84 + 50 * count;
    if (declared == file_bytes) return SaturatingAdd(file_bytes, SaturatingMul(count, kBytesPerTriangle));
    // assimp computes the size in 32 bits: a count that wraps around to the file's size would be
    // taken for binary and read far past the end
    const bool wraps = static_cast<std::uint32_t>(declared) == file_bytes;
    if (wraps || !ascii) {
      Truncated(blame, path,
                "binary STL header declares " + std::to_string(count) + " triangles (" +
                    std::to_string(declared) + " bytes)",
                std::to_string(file_bytes) + " bytes");
    }
  } else if (!ascii) {
    Truncated(blame, path, "binary STL needs an 84-byte header", std::to_string(file_bytes) + " bytes");
  }
  // ASCII: a facet takes at least about 90 bytes of text
  return SaturatingAdd(file_bytes, SaturatingMul(file_bytes / 90 + 1, kBytesPerTriangle));
}

// the bytes of a PLY scalar type, or 0 for a name PLY does not have
std::uint64_t PlyTypeBytes(const std::string& type) {
  static const std::pair<const char*, std::uint64_t> kTypes[] = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  for (const auto& [name, bytes] : kTypes) {
    if (type == name) return bytes;
  }
  return 0;
}

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t binary_row_bytes = 0;  // at least: every scalar, and every list's count
  std::uint64_t properties = 0;
};

// the memory a PLY import needs, or a throw for a header that does not end or whose elements the
// file cannot hold; a header this cannot follow otherwise is left to assimp
std::uint64_t PlyNeeds(const std::string& path, const std::string& head, std::uint64_t file_bytes,
                       const SourceLoc& blame) {
  const std::uint64_t fallback = SaturatingMul(file_bytes, kFileExpansion);
  std::istringstream in(head);
  std::string line;
  std::string format;
  std::vector<PlyElement> elements;
  std::uint64_t header_bytes = 0;
  bool ended = false;
  bool followed = true;  // every element and property line understood
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a line cut off by the end of what was read
    header_bytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header") {
      ended = true;
      break;
    }
    if (word == "format") {
      words >> format;
    } else if (word == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      const bool digits = !count.empty() && count.size() <= 19 &&
                          std::all_of(count.begin(), count.end(), [](char c) { return c >= '0' && c <= '9'; });
      followed = followed && digits;
      e.count = digits ? std::stoull(count) : 0;
      elements.push_back(e);
    } else if (word == "property") {
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // a list holds at least its count
      const std::uint64_t bytes = PlyTypeBytes(type);
      followed = followed && bytes != 0 && !elements.empty();
      if (!elements.empty()) {
        elements.back().binary_row_bytes += bytes;
        elements.back().properties += 1;
      }
    }
  }
  // assimp's PLY reader never returns from a header without its end
  if (!ended) throw InputError(blame, path + ": PLY header has no end_header line: truncated or corrupt");
  if (!followed) return fallback;
  const bool binary = format == "binary_little_endian" || format == "binary_big_endian";
  if (!binary && format != "ascii") return fallback;

  // ASCII: every value takes a character and a separator
  std::uint64_t least = 0;
  std::uint64_t needs = file_bytes;
  std::string declared;
  for (const PlyElement& e : elements) {
    const std::uint64_t row = binary ? e.binary_row_bytes : 2 * e.properties;
    least = SaturatingAdd(least, SaturatingMul(e.count, row));
    needs = SaturatingAdd(needs, SaturatingMul(e.count, kBytesPerPlyElement));
    declared += (declared.empty() ? "" : ", ") + std::to_string(e.count) + " '" + e.name + "'";
  }
  const std::uint64_t body = file_bytes - std::min(file_bytes, header_bytes);
  // the last ASCII value may end the file without its separator
  if (least > body + (binary ? 0 : 1)) {
    Truncated(blame, path, "PLY header declares " + declared + " elements (at least " +
                               std::to_string(least) + " bytes)",
              std::to_string(body) + " bytes after the header");
  }
  return needs;
}

// the memory a glb import needs, or a throw for a header whose length is not the file's
std::uint64_t GlbNeeds(const std::string& path, const std::string& head, std::uint64_t file_bytes,
                       const SourceLoc& blame) {
  const std::uint32_t version = LittleEndian32(head, 4);
  const std::uint64_t declared = LittleEndian32(head, 8);
  if ((version == 1 || version == 2) && declared != file_bytes) {
    Truncated(blame, path, "binary glTF header declares " + std::to_string(declared) + " bytes",
              std::to_string(file_bytes) + " bytes");
  }
  return SaturatingMul(file_bytes, kFileExpansion);
}

std::uint64_t LittleEndian(const std::string& bytes, std::size_t at, std::size_t n) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < n; ++i) {
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  }
  return value;
}

// `n` bytes of the file from `at`, or fewer where it ends
std::string ReadAt(const std::string& path, std::uint64_t at, std::size_t n) {
  std::string bytes(n, '\0');
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(at));
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

// the bytes a zip's entries inflate to, as its central directory declares them (a 3MF is a zip
// whose model entry assimp inflates whole into memory: a zip bomb would take it all), or
// `fallback` where the directory cannot be followed (assimp then says what is wrong)
std::uint64_t ZipNeeds(const std::string& path, std::uint64_t file_bytes, std::uint64_t fallback) {
  // the end record: in the last 64 KiB and 22 bytes, found from the end
  constexpr std::size_t kEndRecord = 22;
  constexpr std::uint64_t kMaxDirectory = std::uint64_t{64} << 20;
  const std::uint64_t tail_at = file_bytes - std::min<std::uint64_t>(file_bytes, 65535 + kEndRecord);
  const std::string tail = ReadAt(path, tail_at, static_cast<std::size_t>(file_bytes - tail_at));
  if (tail.size() < kEndRecord) return fallback;
  std::size_t end = tail.size() - kEndRecord + 1;
  do {
    --end;
  } while (end > 0 && LittleEndian(tail, end, 4) != 0x06054B50);
  if (LittleEndian(tail, end, 4) != 0x06054B50) return fallback;
  std::uint64_t entries = LittleEndian(tail, end + 10, 2);
  std::uint64_t dir_bytes = LittleEndian(tail, end + 12, 4);
  std::uint64_t dir_at = LittleEndian(tail, end + 16, 4);
  // zip64: the locator just before the end record names the zip64 end record
  if ((entries == 0xFFFF || dir_bytes == 0xFFFFFFFF || dir_at == 0xFFFFFFFF) && end >= 20 &&
      LittleEndian(tail, end - 20, 4) == 0x07064B50) {
    const std::string end64 = ReadAt(path, LittleEndian(tail, end - 20 + 8, 8), 56);
    if (end64.size() < 56 || LittleEndian(end64, 0, 4) != 0x06064B50) return fallback;
    entries = LittleEndian(end64, 32, 8);
    dir_bytes = LittleEndian(end64, 40, 8);
    dir_at = LittleEndian(end64, 48, 8);
  }
  if (dir_bytes > kMaxDirectory || dir_at > file_bytes || dir_bytes > file_bytes - dir_at) return fallback;
  const std::string dir = ReadAt(path, dir_at, static_cast<std::size_t>(dir_bytes));
  std::uint64_t inflated = 0;
  std::size_t at = 0;
  for (std::uint64_t e = 0; e < entries; ++e) {
    if (at + 46 > dir.size() || LittleEndian(dir, at, 4) != 0x02014B50) return fallback;
    std::uint64_t size = LittleEndian(dir, at + 24, 4);
    const std::size_t name = LittleEndian(dir, at + 28, 2), extra = LittleEndian(dir, at + 30, 2),
                      comment = LittleEndian(dir, at + 32, 2);
    if (at + 46 + name + extra + comment > dir.size()) return fallback;
    // zip64's extra field holds the real size when the 32-bit one is 0xFFFFFFFF
    for (std::size_t x = at + 46 + name; size == 0xFFFFFFFF && x + 4 <= at + 46 + name + extra;) {
      const std::size_t id = LittleEndian(dir, x, 2), length = LittleEndian(dir, x + 2, 2);
      if (id == 1 && length >= 8 && x + 12 <= dir.size()) size = LittleEndian(dir, x + 4, 8);
      x += 4 + length;
    }
    inflated = SaturatingAdd(inflated, size);
    at += 46 + name + extra + comment;
  }
  return SaturatingAdd(file_bytes, SaturatingMul(inflated, kFileExpansion));
}

// the number after `key` in a /proc or /sys file, in bytes (`kilobytes`: the file says kB)
std::uint64_t ReadNumber(const char* file, const std::string& key, bool kilobytes) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) != 0) continue;
    const std::string rest = line.substr(key.size());
    const std::size_t digit = rest.find_first_of("0123456789");
    if (digit == std::string::npos) return kMax;  // "max": no limit
    const std::uint64_t value = std::stoull(rest.substr(digit));
    return kilobytes ? SaturatingMul(value, 1024) : value;
  }
  return kMax;
}

}  // namespace

std::uint64_t AvailableMemoryBytes() {
  std::uint64_t available = ReadNumber("/proc/meminfo", "MemAvailable:", true);
  const std::uint64_t limit = ReadNumber("/sys/fs/cgroup/memory.max", "", false);
  const std::uint64_t used = ReadNumber("/sys/fs/cgroup/memory.current", "", false);
  if (limit != kMax && used != kMax) available = std::min(available, limit - std::min(limit, used));
  return available;
}

void PrecheckMeshFile(const std::string& path, std::uint64_t file_bytes, std::uint64_t memory_bytes,
                      const SourceLoc& blame) {
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(file_bytes, kHeadBytes)), '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));

  std::uint64_t needs = SaturatingMul(file_bytes, kFileExpansion);
  if (head.size() >= 4 && (head.compare(0, 4, "ply\n") == 0 || head.compare(0, 4, "PLY\n") == 0 ||
                           head.compare(0, 5, "ply\r\n") == 0 || head.compare(0, 5, "PLY\r\n") == 0)) {
    needs = PlyNeeds(path, head, file_bytes, blame);
  } else if (head.size() >= 12 && head.compare(0, 4, "glTF") == 0) {
    needs = GlbNeeds(path, head, file_bytes, blame);
  } else if (head.size() >= 4 && head.compare(0, 4, "PK\x03\x04") == 0) {
    needs = std::max(needs, ZipNeeds(path, file_bytes, needs));
  } else if (LowerExtension(path) == ".stl") {
    needs = StlNeeds(path, head, file_bytes, blame);
  }
  if (needs > memory_bytes) {
    throw InputError(blame, path + ": reading this mesh needs about " + FormatBytes(needs) +
                                " of memory, more than the " + FormatBytes(memory_bytes) + " available");
  }
}

}  // namespace unfurl
