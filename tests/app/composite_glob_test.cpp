// Tests of app/composite.cpp's '*' patterns (GlobMatch, ExpandColumns): what they match, and that a
// pattern of any length or any number of stars is matched without recursion (std::regex overflowed
// the stack on ~100k characters and gave up on 100k stars with no file:line).
#include "app/composite.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl {
namespace {

DataTable Table() {
  DataTable table;
  table.columns = {"t_s", "rib0_deg", "rib1_deg", "rib10_deg", "ring_rib0_deg", "theta1_deg", "x.y(mm)"};
  return table;
}

TEST(CompositeGlobTest, StarMatchesAnyRunAndOtherCharactersThemselves) {
  EXPECT_TRUE(GlobMatch("rib*_deg", "rib0_deg"));
  EXPECT_TRUE(GlobMatch("rib*_deg", "rib_deg"));  // a star may match nothing
  EXPECT_TRUE(GlobMatch("*", ""));
  EXPECT_TRUE(GlobMatch("**a**", "a"));
  EXPECT_TRUE(GlobMatch("*_deg", "ring_rib0_deg"));
  EXPECT_TRUE(GlobMatch("a*b*c", "aXbYbZc"));
  EXPECT_FALSE(GlobMatch("rib*_deg", "ring_rib0_deg"));  // anchored at both ends
  EXPECT_FALSE(GlobMatch("rib*", "xrib"));
  EXPECT_FALSE(GlobMatch("a*b*c", "aXbYbZ"));
  EXPECT_FALSE(GlobMatch("", "a"));
  // regex characters are plain characters
  EXPECT_TRUE(GlobMatch("x.y(*)", "x.y(mm)"));
  EXPECT_FALSE(GlobMatch("x.y(*)", "xzy(mm)"));
  EXPECT_FALSE(GlobMatch("rib.*", "rib0_deg"));
}

TEST(CompositeGlobTest, ExpandColumnsInTableOrder) {
  EXPECT_EQ(ExpandColumns({"rib*_deg"}, Table(), SourceLoc{"s.toml", 3, 5}, "y"),
            (std::vector<std::string>{"rib0_deg", "rib1_deg", "rib10_deg"}));
  EXPECT_EQ(ExpandColumns({"x.y(*)"}, Table(), SourceLoc{"s.toml", 3, 5}, "y"), std::vector<std::string>{"x.y(mm)"});
}

TEST(CompositeGlobTest, AHundredThousandCharacterPatternIsAnInputError) {
  // the parser caps a pattern's length (scene_bounds_test.cpp); the matcher holds without it
  const std::string pattern = "rib" + std::string(100000, 'x') + "*_deg";
  try {
    ExpandColumns({pattern}, Table(), SourceLoc{"s.toml", 3, 5}, "y");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.toml:3:5: error: y: no column matches 'ribxxx", 0), 0u) << e.what();
  }
}

TEST(CompositeGlobTest, AHundredThousandStarsMatchEveryColumn) {
  const std::string stars(100000, '*');
  EXPECT_EQ(ExpandColumns({stars}, Table(), SourceLoc{"s.toml", 3, 5}, "y").size(), Table().columns.size());
  EXPECT_TRUE(GlobMatch(stars + "a" + stars, "bab"));
}

TEST(CompositeGlobTest, ColumnMeaningsWithoutRegex) {
  // the thesis's symbols, read as prefix, number, suffix (they were std::regex rules)
  EXPECT_EQ(MeaningOfColumn("theta12_deg").quantity, "\xCE\xB8\xE2\x82\x81\xE2\x82\x82");  // θ₁₂
  EXPECT_EQ(MeaningOfColumn("theta2_dot_deg_s").quantity, "d\xCE\xB8\xE2\x82\x82/dt");
  EXPECT_EQ(MeaningOfColumn("p3_x_mm").quantity, "p\xE2\x82\x83 x");
  EXPECT_EQ(MeaningOfColumn("ring_rib2_deg").quantity, "ring rib 2");
  EXPECT_EQ(MeaningOfColumn("rib10_rate_deg_s").quantity, "rib 10 rate");
  EXPECT_EQ(MeaningOfColumn("rope3_N").quantity, "rope 3 tension");
  EXPECT_EQ(MeaningOfColumn("latched4").quantity, "rib 4 latched");
  // no number, or not only digits: the words
  EXPECT_EQ(MeaningOfColumn("p_x_mm").quantity, "p x");
  EXPECT_EQ(MeaningOfColumn("rib1a_deg").quantity, "rib1a");
}

}  // namespace
}  // namespace unfurl
