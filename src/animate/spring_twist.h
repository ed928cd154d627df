// A helical torsion spring wound by its load: a mesh of the spring in its free state (coil about
// the z axis, rib arm in the lowest wire plane, fixed arm in the highest) twisted about z.
#pragma once

#include "core/mesh.h"

namespace unfurl {

// The spring `free_spring` (frame H, coil axis z) wound by `wind_rad` (counter-clockwise about
// +z): the rib arm's plane (z within one wire diameter of the lowest point) turns by the whole
// wind, the fixed arm's (within one wire diameter of the highest) stays, and the coil between
// turns by the wind times its fraction of the way from the fixed end to the rib end, as a coil
// twists under a moment that is the same along it. Normals turn with their vertices.
TriangleMesh TwistSpring(const TriangleMesh& free_spring, double wire_diameter_mm, double wind_rad);

}  // namespace unfurl
