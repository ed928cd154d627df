// Clean-up of imported triangles: degenerate triangles dropped, and normals generated with a crease
// angle so that a CAD part's flat faces stay flat and its fillets and cylinders shade smooth.
#pragma once

#include <cstddef>

#include "core/mesh.h"

namespace unfurl {

// Removes the triangles of `mesh` that have zero area (their corners collinear, to a relative
// 1e-12 of the longest edge squared) or a vertex index repeated. Vertices are left as they are.
// Returns how many triangles were removed.
std::size_t DropDegenerateTriangles(TriangleMesh* mesh);

// `mesh` with new normals, its positions and triangles unchanged: corners at bitwise equal positions
// are welded, and a corner's normal is the mean of the faces around its vertex whose normals are
// within `crease_deg` of its own face's, each weighted by its angle at that vertex (so a prism's
// wall shades as the mean of its two sides). Vertices are split wherever two corners' normals
// differ, and shared where they agree; the vertex order follows the triangles. crease_deg in
// [0, 180]: 0 shades every face flat, 180 smooths everything.
TriangleMesh WithCreasedNormals(const TriangleMesh& mesh, double crease_deg);

}  // namespace unfurl
