// Nearest-name suggestions for typos.
#include "core/suggest.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

TEST(SuggestTest, EditDistance) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("", "abc"), 3);
  EXPECT_EQ(EditDistance("L3_mm", "L2_mm"), 1);
}

TEST(SuggestTest, SuggestsOnlyLikelyTypos) {
  EXPECT_EQ(NearestName("--sizee", {"--size", "--out", "--frames"}), "--size");
  EXPECT_EQ(NearestName("--colour", {"--size", "--out"}), "");
  EXPECT_EQ(DidYouMean("rockr", {"rocker", "slider"}), "; did you mean 'rocker'?");
  EXPECT_EQ(DidYouMean("zzzzzz", {"rocker"}), "");
}

}  // namespace
}  // namespace unfurl
