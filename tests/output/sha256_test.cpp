// SHA-256 against the FIPS 180-2/180-4 example vectors and known answers at every padding edge.
#include "output/sha256.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace unfurl {
namespace {

std::string Hash(const std::string& text) {
  return Sha256Hex(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

TEST(Sha256Test, KnownVectors) {
  // FIPS 180-2 appendix B: "abc" (B.1), the 448-bit message (B.2), a million 'a' (B.3)
  EXPECT_EQ(Hash(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Hash("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Hash("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Hash(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, KnownAnswersAtThePaddingBoundaries) {
  // n bytes of 'a': at 55 the 0x80 and the 8-byte length still fit one block, at 56 they spill
  // into a second; 63, 64 and 65 straddle a full block, 119 and 120 the same edges one block on.
  // The answers come from `head -c N /dev/zero | tr '\0' a | sha256sum` (GNU coreutils) and agree
  // with python3's hashlib.sha256(b'a' * N).hexdigest(); neither shares code with ours.
  const struct {
    std::size_t length;
    const char* hex;
  } kCases[] = {
      {0, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
      {1, "ca978112ca1bbdcafac231b39a23dc4da786eff8147c4e72b9807785afee48bb"},
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
      {128, "6836cf13bac400e9105071cd6af47084dfacad4e5e302c94bfed24e013afb73e"},
  };
  for (const auto& c : kCases) {
    EXPECT_EQ(Hash(std::string(c.length, 'a')), c.hex) << c.length << " bytes of 'a'";
  }
}

TEST(Sha256Test, EveryByteValue) {
  // bytes 0..255 once each: a byte taken as a signed char would change the answer, and the
  // vector overload must agree with the pointer one. The answer is python3's
  // hashlib.sha256(bytes(range(256))).hexdigest(), the same as sha256sum's.
  std::vector<std::uint8_t> bytes(256);
  for (int i = 0; i < 256; ++i) bytes[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(Sha256Hex(bytes), "40aff2e9d2d8922e47afd4648e6967497158785fbd1da870e7110266bf944880");
}

}  // namespace
}  // namespace unfurl
