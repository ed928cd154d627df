// `unfurl render --compare GOLDEN_DIR [--update-golden]`: the figures a render wrote, diffed against
// reference images matched by file name (alternates name_1.png, name_2.png... as VTK keeps them
// per renderer), a report under the output folder, and the references rewritten only when asked.
#pragma once

#include <string>
#include <vector>

#include "image/diff.h"

namespace unfurl {

struct GoldenRequest {
  std::string golden_dir;   // "" when --compare was not given
  bool update = false;      // --update-golden: replace failing or missing references
  bool add_alternate = false;  // --add-alternate: a failing figure becomes name_N.png beside the others
  DiffOptions diff;
  bool quiet = false;       // render --quiet: nothing on stdout unless a figure fails
  bool requested() const { return !golden_dir.empty(); }
};

// Takes --compare DIR, --update-golden, --add-alternate and the diff tolerances (DiffOptionSpecs)
// out of a render's arguments, so that the render parses the rest as before. Throws InputError for
// a bad value, a tolerance without --compare, or --compare naming a folder that does not exist
// (without --update-golden, which creates it).
GoldenRequest TakeGoldenOptions(std::vector<std::string>* args);

// Compares out_root/<figure> for each figure path ("figures/x.png") with golden_dir/x.png or its
// alternates; writes out_root/compare/index.html; prints one line a failing figure and a summary
// (with `quiet`, only when one fails).
// A figure with no reference fails, and so does a reference with no figure when `all_views` (a
// render of every view). With --update-golden the failing and missing references are written (PNG
// at zlib level 9: the same pixels in a few per cent fewer bytes), references of figures no longer drawn removed
// (all_views only), and golden_dir/golden.json records each reference's renderer and unfurl
// version. Returns the exit code: 0 all pass (or updated), 1 some fail.
int CompareWithGolden(const GoldenRequest& request, const std::string& out_root, const std::vector<std::string>& figures,
                      bool all_views, const std::string& renderer, const std::string& size);

}  // namespace unfurl
