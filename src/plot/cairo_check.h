// Status checks of Cairo objects as they are made: a surface Cairo cannot make (wider or taller
// than 32767 px, no memory) is an inert "nil" surface whose pixels are NULL, so each
// cairo_*_surface_create and cairo_create in unfurl is followed by one of these.
#pragma once

#include <cairo.h>

#include <string>

namespace unfurl {

// Throw SystemError "<what>: error: cairo cannot make a W x H picture: <Cairo's text>" (the size
// where given, else Cairo's text alone) unless `surface` (or `cr`) is in CAIRO_STATUS_SUCCESS.
// They do not destroy the object: a nil object is Cairo's static one, and the caller's RAII owns
// the rest.
void CheckCairoSurface(cairo_surface_t* surface, const std::string& what, int width = 0, int height = 0);
void CheckCairoContext(cairo_t* cr, const std::string& what);

}  // namespace unfurl
