// Status checks of new Cairo objects (cairo_check.h).
#include "plot/cairo_check.h"

#include "core/error.h"

namespace unfurl {

void CheckCairoSurface(cairo_surface_t* surface, const std::string& what, int width, int height) {
  const cairo_status_t status = cairo_surface_status(surface);
  if (status == CAIRO_STATUS_SUCCESS) return;
  const std::string size =
      width > 0 ? " a " + std::to_string(width) + " x " + std::to_string(height) + " px picture" : " a surface";
  throw SystemError(what, "cairo cannot make" + size + ": " + cairo_status_to_string(status));
}

void CheckCairoContext(cairo_t* cr, const std::string& what) {
  const cairo_status_t status = cairo_status(cr);
  if (status == CAIRO_STATUS_SUCCESS) return;
  throw SystemError(what, std::string("cairo cannot draw: ") + cairo_status_to_string(status));
}

}  // namespace unfurl
