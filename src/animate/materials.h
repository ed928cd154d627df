// The built-in materials a scene's parts name (scene/scene_parser.h lists the names it accepts).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "animate/draw_list.h"

namespace unfurl {

// The material called `name`, or nothing for an unknown name.
std::optional<Material> BuiltinMaterial(const std::string& name);

// sRGB 0..1 to linear light, per channel (IEC 61966-2-1).
Eigen::Vector3f SrgbToLinear(const Eigen::Vector3d& srgb);

}  // namespace unfurl
