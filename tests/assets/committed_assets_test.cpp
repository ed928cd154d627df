// What is committed in assets/ is exactly what the generator makes: a change to a part's code or
// dimensions must come with `unfurl assets` re-run, or this fails.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "assets/mesh_io.h"
#include "assets/thesis_parts.h"

namespace unfurl {
namespace {

TEST(CommittedAssets, EqualWhatTheGeneratorWrites) {
  for (const GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    const std::string path = std::string(UNFURL_SOURCE_DIR) + "/assets/" + part.file_stem + ".glb";
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path << " is missing: run `build/unfurl assets`";
    const std::vector<std::uint8_t> committed((std::istreambuf_iterator<char>(in)),
                                              std::istreambuf_iterator<char>());
    EXPECT_TRUE(committed == ExportGlb(part.mesh))
        << path << " differs from the generator's output: run `build/unfurl assets` and commit";
  }
}

}  // namespace
}  // namespace unfurl
