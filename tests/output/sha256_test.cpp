// SHA-256 against the FIPS 180-4 example vectors and across block boundaries.
#include "output/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace unfurl {
namespace {

std::string Hash(const std::string& text) {
  return Sha256Hex(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

TEST(Sha256Test, KnownVectors) {
  EXPECT_EQ(Hash(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Hash("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Hash("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Hash(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, LengthsAroundTheBlockEdgeDiffer) {
  // 55, 56 and 64 bytes exercise the one- and two-block tails
  EXPECT_EQ(Hash(std::string(55, 'x')).size(), 64u);
  EXPECT_NE(Hash(std::string(55, 'x')), Hash(std::string(56, 'x')));
  EXPECT_NE(Hash(std::string(63, 'x')), Hash(std::string(64, 'x')));
}

}  // namespace
}  // namespace unfurl
