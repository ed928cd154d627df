// A view that draws nothing (blank_view.h).
#include "app/blank_view.h"

#include <cstdio>
#include <cstring>
#include <set>

#include "core/warning.h"

namespace unfurl {

namespace {

// the views warned about in this run; the GL thread alone renders, so no lock
std::set<std::string>& Warned() {
  static std::set<std::string> warned;
  return warned;
}

}  // namespace

bool WarnedDrawsNothing(const ViewDesc& view) { return Warned().count(view.name.value) > 0; }

bool ShowsOnlyBackground(Renderer& renderer, const DrawList& list, const Image& image) {
  if (list.items.empty()) return false;  // nothing to draw is what was asked for
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.rgba.data() + static_cast<std::size_t>(y) * row_bytes;
    for (std::size_t x = 4; x < row_bytes; x += 4) {
      if (std::memcmp(row, row + x, 4) != 0) return false;
    }
  }
  DrawList background = list;
  background.items.clear();
  Image alone;
  renderer.Render(background, &alone);
  return alone.rgba == image.rgba;
}

void WarnDrawsNothing(const ViewDesc& view, double t_s) {
  if (!Warned().insert(view.name.value).second) return;
  char when[48];
  std::snprintf(when, sizeof when, "%.3f", t_s);
  Warn(view.loc, "view '" + view.name.value + "' draws nothing at t = " + when +
                     " s: the picture is the background alone (a part far from the others, or out of the "
                     "camera's view?)");
}

}  // namespace unfurl
