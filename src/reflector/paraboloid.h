// The design surface of a prime-focus reflector, a paraboloid of revolution z = r^2 / (4 F) in its
// own frame A, and a mesh's axial deviation from it (docs/surface-accuracy.md).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/mesh.h"

namespace unfurl {

// Frame A: origin at the vertex, +z along the axis toward the focus, so the focus is (0, 0, F).
struct Paraboloid {
  double focal_length_mm = 1600;
  Eigen::Isometry3d X_MA = Eigen::Isometry3d::Identity();  // A in the mesh's frame M (W for the gores)
};

// How a surface integral weights each piece of the mesh: by its area projected on the aperture
// plane (A's xy), as uniform illumination does and as the closed forms assume, or by its own area.
enum class AreaWeighting { kAperture, kSurface };

// Δz = z_A - r_A^2 / (4 F) for a point p_MP (mm): its axial distance from the paraboloid, positive
// toward the focus. Precondition: F > 0 (AxialDeviationPerVertex checks it).
double AxialDeviationMm(const Paraboloid& paraboloid, const Eigen::Vector3d& p_MP);

// cos^2(theta / 2) = 1 / (1 + r^2 / (4 F^2)) at radius r (mm) from the axis, theta the angle at the
// focus between the axis and the point: an axial displacement Δz there lengthens the feed-to-
// aperture path by 2 Δz cos^2(theta / 2), so Δz cos^2(theta / 2) is the half-path-length error.
double HalfPathWeight(const Paraboloid& paraboloid, double r_mm);

// Δz of every vertex of `mesh` (positions in M), in vertex order, for colouring the mesh by its
// deviation. Throws InputError if F is not a positive finite number.
std::vector<double> AxialDeviationPerVertex(const TriangleMesh& mesh, const Paraboloid& paraboloid);

// Throws InputError unless F is a positive finite number; `what` names the caller in the message.
void CheckParaboloid(const Paraboloid& paraboloid, const char* what);

}  // namespace unfurl
