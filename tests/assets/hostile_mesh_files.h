// Mesh files that have crashed or hung assimp (issue 14, item 11), made at run time (tests only):
// a glTF node chain thousands deep, 3MF zips that name a missing model or inflate to gigabytes,
// and files that name a FIFO beside them. Link ZLIB::ZLIB.
#pragma once

#include <sys/stat.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace unfurl::testing {

// a glTF 2.0 (JSON) whose nodes n0 → n1 → ... form one chain `depth` deep, the last holding a
// triangle; `buffer_uri` empty: the triangle's bytes inline as a data uri
inline std::string DeepGltf(int depth, const std::string& buffer_uri = "") {
  std::string nodes;
  for (int i = 0; i + 1 < depth; ++i) {
    nodes += "{\"name\":\"n" + std::to_string(i) + "\",\"children\":[" + std::to_string(i + 1) + "]},";
  }
  nodes += "{\"name\":\"n" + std::to_string(depth - 1) + "\",\"mesh\":0}";
  // (0,0,0) (1,0,0) (0,1,0) as little-endian floats, base64
  const std::string data = "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
  return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[" + nodes +
         "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\","
         "\"min\":[0,0,0],\"max\":[1,1,0]}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
         "\"buffers\":[{\"byteLength\":36,\"uri\":\"" + (buffer_uri.empty() ? data : buffer_uri) + "\"}]}";
}

// an OBJ triangle that names its material library `mtllib`
inline std::string ObjWithMtllib(const std::string& mtllib) {
  return "mtllib " + mtllib + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
}

// one entry of a zip: `data` as stored (method 0) or raw deflate (method 8) of `size` bytes
struct ZipEntry {
  std::string name;
  std::string data;
  std::uint16_t method = 0;
  std::uint32_t crc = 0;
  std::uint64_t size = 0;
};

inline ZipEntry StoredEntry(const std::string& name, const std::string& text) {
  return ZipEntry{name, text, 0,
                  static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(text.data()),
                                                   static_cast<uInt>(text.size()))),
                  text.size()};
}

// an entry of `gib` GiB of zeros, deflated to about a thousandth: one MiB deflated and fully
// flushed gives the same bytes for every further MiB
inline ZipEntry ZerosEntry(const std::string& name, int gib) {
  const std::string mib(1 << 20, '\0');
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY);
  std::string block(1 << 16, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(mib.data()));
  z.avail_in = static_cast<uInt>(mib.size());
  z.next_out = reinterpret_cast<Bytef*>(block.data());
  z.avail_out = static_cast<uInt>(block.size());
  deflate(&z, Z_FULL_FLUSH);
  block.resize(block.size() - z.avail_out);
  std::string tail(64, '\0');
  z.next_out = reinterpret_cast<Bytef*>(tail.data());
  z.avail_out = static_cast<uInt>(tail.size());
  deflate(&z, Z_FINISH);
  tail.resize(tail.size() - z.avail_out);
  deflateEnd(&z);
  ZipEntry e{name, "", 8, 0, static_cast<std::uint64_t>(gib) << 30};
  const std::uint32_t one = static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(mib.data()), 1 << 20));
  for (int i = 0; i < gib * 1024; ++i) {
    e.data += block;
    e.crc = static_cast<std::uint32_t>(crc32_combine(e.crc, one, 1 << 20));
  }
  e.data += tail;
  return e;
}

// a zip of `entries` (zip64 sizes where an entry needs them)
inline std::string Zip(const std::vector<ZipEntry>& entries) {
  std::string out;
  auto put = [&out](std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  };
  std::vector<std::uint64_t> offsets;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t directory = out.size();
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const ZipEntry& e = entries[i];
      const bool zip64 = e.size >= 0xFFFFFFFF;
      const std::uint64_t small_size = zip64 ? 0xFFFFFFFF : e.size;
      const std::uint64_t small_data = zip64 ? 0xFFFFFFFF : e.data.size();
      if (pass == 0) offsets.push_back(out.size());
      put(pass == 0 ? 0x04034B50 : 0x02014B50, 4);
      if (pass == 1) put(45, 2);
      put(45, 2), put(0, 2), put(e.method, 2), put(0, 4), put(e.crc, 4), put(small_data, 4), put(small_size, 4);
      put(e.name.size(), 2), put(zip64 ? 20 : 0, 2);
      if (pass == 1) put(0, 2), put(0, 2), put(0, 2), put(0, 4), put(offsets[i], 4);
      out += e.name;
      if (zip64) put(1, 2), put(16, 2), put(e.size, 8), put(e.data.size(), 8);
      if (pass == 0) out += e.data;
    }
    if (pass == 1) {
      const std::size_t directory_bytes = out.size() - directory;
      put(0x06054B50, 4), put(0, 2), put(0, 2), put(entries.size(), 2), put(entries.size(), 2);
      put(directory_bytes, 4), put(directory, 4), put(0, 2);
    }
  }
  return out;
}

inline const char* kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?><Types "
    "xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\"><Default Extension=\"rels\" "
    "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/><Default Extension=\"model\" "
    "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/></Types>";
inline const char* kRels =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?><Relationships "
    "xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\"><Relationship "
    "Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/></Relationships>";

// a 3MF whose _rels/.rels names /3D/3dmodel.model, which the zip does not hold
inline std::string ThreeMfWithoutModel() {
  return Zip({StoredEntry("[Content_Types].xml", kContentTypes), StoredEntry("_rels/.rels", kRels)});
}

// a 3MF whose model entry inflates to `gib` GiB of zeros, as its directory honestly says
inline std::string ThreeMfZipBomb(int gib) {
  return Zip({StoredEntry("[Content_Types].xml", kContentTypes), StoredEntry("_rels/.rels", kRels),
              ZerosEntry("3D/3dmodel.model", gib)});
}

// a FIFO at `path` (a private one in a scratch folder, never under /dev)
inline void MakeFifo(const std::filesystem::path& path) {
  std::filesystem::remove(path);
  ::mkfifo(path.c_str(), 0600);
}

}  // namespace unfurl::testing
