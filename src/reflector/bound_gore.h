// A user's own gore mesh (one deployed gore exported from CAD) bound to the gore grid between two
// ribs, and deformed with it: each vertex keeps its place across and along the gore and its offset
// from the gore's surface, on every gore of the ring, however far the ribs have closed.
#pragma once

#include <vector>

#include "core/error.h"
#include "core/mesh.h"
#include "reflector/gore_surface.h"

namespace unfurl {

// Where a vertex sits on the gore grid: fractional row (along the ribs) and column (across, 0 at
// rib a), and its distance from the surface along the grid's normal (toward the focus > 0), mm.
struct GoreCoord {
  double row = 0, column = 0, offset_mm = 0;
};

struct BoundGore {
  TriangleMesh mesh;               // the user's gore as read (positions are replaced when deformed)
  std::vector<GoreCoord> coords;   // one a vertex
  double max_offset_mm = 0;        // the farthest vertex from the deployed grid's surface
  int outside = 0;                 // vertices beyond the grid's rows or columns (clamped onto its edge)
};

// Binds `gore_W` (mm, in W with the antenna deployed) to gore `gore_index` of `deployed`. Each
// vertex is projected onto the gore's grid (its quads taken as bilinear patches). Throws
// InputError at `loc` for an empty mesh, a gore index out of range, or a vertex that is not finite.
BoundGore BindGoreMesh(const TriangleMesh& gore_W, const GoreSurface& deployed, int gore_index,
                       const SourceLoc& loc);

// The bound gore placed on every gore of `now` (same ring as at binding: the same rows and
// columns): one mesh, gore after gore, normals recomputed from the deformed triangles.
TriangleMesh DeformBoundGore(const BoundGore& bound, const GoreSurface& now);

}  // namespace unfurl
