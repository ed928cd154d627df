// Which of a mesh's triangles may be drawn with back-face culling: those of its closed parts.
// A part is a set of triangles joined through shared edges (corners joined by bitwise equal
// position); it is closed when every edge is met by exactly two of its triangles, running opposite
// ways (a consistently wound, watertight shell). Seen from outside a closed shell, its nearest
// surface is always facing the eye, so the faces turned away can be skipped without changing a
// pixel; open shells (a gore, a sheet) show both sides and are drawn whole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace unfurl {

// The mesh's triangles, reordered: first those of closed parts wound outward (positive enclosed
// volume: cull back faces), then those of closed parts wound inward (inside-out: their visible
// side is their back, so cull front faces), then the rest (no culling). Each triangle's corners
// keep their order, so front faces stay front faces. Degenerate triangles go with the open rest.
struct CullOrder {
  std::vector<std::uint32_t> indices;  // the mesh's indices, triangles reordered
  std::size_t outward_indices = 0;     // how many indices of closed parts wound outward lead
  std::size_t inward_indices = 0;      // and of closed parts wound inward follow them
};

// Precondition: every index is in range (the renderer checks before it calls this).
CullOrder OrderForCulling(const TriangleMesh& mesh);

}  // namespace unfurl
