// The rope drawn between two points each frame: a thin tube, straight when taut, sagging in a
// parabola when its free length exceeds the distance it spans.
#pragma once

#include <Eigen/Core>

#include "core/mesh.h"

namespace unfurl {

// A tube of `radius_mm` from p_WA to p_WB (world, mm). With free_length_mm above |B - A| the rope
// hangs toward `sag_W` (any length > 0, not along A-B) as the parabola of that arc length, its
// depth capped at a third of the span; otherwise it is straight. Open ends; smooth normals.
TriangleMesh RopeMesh(const Eigen::Vector3d& p_WA, const Eigen::Vector3d& p_WB, double free_length_mm,
                      const Eigen::Vector3d& sag_W, double radius_mm);

}  // namespace unfurl
