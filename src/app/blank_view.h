// Whether a view's frame shows any of its parts: a picture of nothing but the background (a part
// moved 1e30 mm away, a camera framing a box that huge) is warned about, once a view (issue 14).
#pragma once

#include <string>

#include "animate/draw_list.h"
#include "core/image.h"
#include "render/renderer.h"
#include "scene/scene_desc.h"

namespace unfurl {

// Whether `image`, as `renderer` drew `list` (before any overlay), is the background alone: every
// row one colour (the background is a vertical gradient) and the same bytes as `renderer` draws
// for `list` without its items. Judged from the picture, not from the geometry, so that it holds
// whatever hid the parts; it costs a scan up to the first row with a part in it, and a second draw
// only for a picture that passes that scan.
bool ShowsOnlyBackground(Renderer& renderer, const DrawList& list, const Image& image);

// Warns, the first time a view is named in this run, that `view` draws nothing at t_s: one line
// at the view's scene line, "view 'NAME' draws nothing at t = T s: ...".
void WarnDrawsNothing(const ViewDesc& view, double t_s);
// whether WarnDrawsNothing has warned about `view` already: then its frames need no checking
bool WarnedDrawsNothing(const ViewDesc& view);

}  // namespace unfurl
