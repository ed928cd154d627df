// Tests of the [[part]] keys that say how a mesh is taken from its file (scene/scene_parser.cpp):
// node, units, crease_deg, with their defaults, locations and the exact text of each error.
#include "scene/parse_error.h"
#include "scene/scene_parser.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace unfurl {
namespace {

const std::string kPart = "[[part]]\nname = \"rib\"\nfile = \"cad/antenna.step.glb\"\nbody = \"rocker\"\n";

// every error here is read as scenes/s.toml
std::string ErrorOf(std::string_view text) { return testing::ErrorOf(text, "scenes/s.toml"); }

TEST(SceneParserPartTest, DefaultsTakeTheWholeFileInMillimetresWithA30DegreeCrease) {
  const SceneDesc scene = ParseScene(kPart, "scenes/s.toml");
  ASSERT_EQ(scene.parts.size(), 1u);
  const PartDesc& p = scene.parts[0];
  EXPECT_EQ(p.node.value, "");
  EXPECT_EQ(p.units.value, "mm");
  EXPECT_EQ(p.mm_per_unit, 1.0);
  EXPECT_EQ(p.crease_deg.value, 30.0);
  EXPECT_EQ(p.resolved_path, "scenes/cad/antenna.step.glb");
}

TEST(SceneParserPartTest, NodeUnitsAndCreaseAreReadWithTheirLines) {
  const SceneDesc scene =
      ParseScene(kPart + "node = \"rib_left\"\nunits = \"in\"\ncrease_deg = 12.5\n", "scenes/s.toml");
  const PartDesc& p = scene.parts[0];
  EXPECT_EQ(p.node.value, "rib_left");
  EXPECT_EQ(p.node.loc.line, 5);
  EXPECT_EQ(p.node.loc.column, 8);
  EXPECT_EQ(p.units.value, "in");
  EXPECT_EQ(p.mm_per_unit, 25.4);
  EXPECT_EQ(p.crease_deg.value, 12.5);
  EXPECT_EQ(p.crease_deg.loc.line, 7);
  for (const auto& [unit, mm] : {std::pair<const char*, double>{"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}}) {
    EXPECT_EQ(ParseScene(kPart + "units = \"" + unit + "\"\n", "s.toml").parts[0].mm_per_unit, mm) << unit;
  }
}

TEST(SceneParserPartTest, BadValuesAreNamed) {
  EXPECT_EQ(ErrorOf(kPart + "units = \"mmm\"\n"), "scenes/s.toml:5:9: error: unknown unit 'mmm'; did you mean 'mm'?");
  EXPECT_EQ(ErrorOf(kPart + "units = \"furlongs\"\n"),
            "scenes/s.toml:5:9: error: unknown unit 'furlongs'; valid names: mm, cm, m, in");
  EXPECT_EQ(ErrorOf(kPart + "units = 1000\n"), "scenes/s.toml:5:9: error: 'units' must be a string");
  EXPECT_EQ(ErrorOf(kPart + "crease_deg = 200\n"),
            "scenes/s.toml:5:14: error: 'crease_deg' must be in [0, 180], got 200");
  EXPECT_EQ(ErrorOf(kPart + "crease_deg = -1\n"),
            "scenes/s.toml:5:14: error: 'crease_deg' must be in [0, 180], got -1");
  EXPECT_EQ(ErrorOf(kPart + "node = \"\"\n"), "scenes/s.toml:5:8: error: 'node' must not be empty");
  EXPECT_EQ(ErrorOf(kPart + "node = 3\n"), "scenes/s.toml:5:8: error: 'node' must be a string");
  EXPECT_EQ(ErrorOf(kPart + "crease = 20\n"),
            "scenes/s.toml:5:1: error: unknown key 'crease' in [[part]]; did you mean 'crease_deg'?");
  EXPECT_EQ(ErrorOf(kPart + "unit = \"cm\"\n"),
            "scenes/s.toml:5:1: error: unknown key 'unit' in [[part]]; did you mean 'units'?");
}

}  // namespace
}  // namespace unfurl
