// The built-in materials a scene's parts name (scene/scene_parser.h lists the names it accepts).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "animate/draw_list.h"

namespace unfurl {

// The material called `name`, or nothing for an unknown name.
std::optional<Material> BuiltinMaterial(const std::string& name);

// The name a legend gives built-in material `name` ("gold_mesh": "gold-plated Mo knit"); `name`
// itself for one it does not know.
std::string MaterialDisplayName(const std::string& name);

// linear light to sRGB 0..1, per channel (IEC 61966-2-1), clamped to [0, 1]
Eigen::Vector3d LinearToSrgb(const Eigen::Vector3f& linear);

// sRGB 0..1 to linear light, per channel (IEC 61966-2-1).
Eigen::Vector3f SrgbToLinear(const Eigen::Vector3d& srgb);

}  // namespace unfurl
