// The rope drawn between two points each frame: a thin tube, straight when taut, sagging in a
// parabola when its free length exceeds the distance it spans.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace unfurl {

// A tube of `radius_mm` from p_WA to p_WB (world, mm). With free_length_mm above |B - A| the rope
// hangs toward `sag_W` (any length > 0, not along A-B) as the parabola of that arc length, its
// depth capped at a third of the span; otherwise it is straight. Open ends; smooth normals.
TriangleMesh RopeMesh(const Eigen::Vector3d& p_WA, const Eigen::Vector3d& p_WB, double free_length_mm,
                      const Eigen::Vector3d& sag_W, double radius_mm);

// A tube of `radius_mm` along `path` (world, mm), for a path that lies in a plane whose normal is
// `side_W` (each ring is square to the path, spanned by side_W and path tangent x side_W); closed
// joins the last point to the first. Smooth normals, open ends. Fewer than 2 points: no mesh.
TriangleMesh TubeMesh(const std::vector<Eigen::Vector3d>& path, double radius_mm, const Eigen::Vector3d& side_W,
                      bool closed, const std::string& name);

}  // namespace unfurl
