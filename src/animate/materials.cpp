// Values for the built-in materials: metallic/roughness, base colours in linear light.
#include "animate/materials.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace unfurl {

std::optional<Material> BuiltinMaterial(const std::string& name) {
  struct Named {
    const char* name;
    Material material;
  };
  // bare metals are metallic with their measured reflectances; anodised aluminium is a coloured
  // dielectric layer over metal, approximated as partly metallic; honeycomb panels are painted
  static const Named kTable[] = {
      {"aluminium", {{0.91f, 0.92f, 0.92f}, 1.0f, 0.38f}},
      {"anodised_grey", {{0.16f, 0.17f, 0.18f}, 0.5f, 0.45f}},
      {"anodised_blue", {{0.05f, 0.15f, 0.50f}, 0.5f, 0.38f}},
      {"anodised_red", {{0.50f, 0.05f, 0.04f}, 0.5f, 0.38f}},
      {"honeycomb", {{0.70f, 0.68f, 0.62f}, 0.0f, 0.65f}},
      {"steel", {{0.56f, 0.57f, 0.58f}, 1.0f, 0.28f}},
      {"brass", {{0.91f, 0.70f, 0.35f}, 1.0f, 0.30f}},
      {"rubber", {{0.02f, 0.02f, 0.02f}, 0.0f, 0.90f}},
      // gold-plated molybdenum knit (§5.5): gold's reflectance, rough from the wires' scatter,
      // and see-through: about half the light passes the knit's open loops
      {"gold_mesh", {{0.62f, 0.40f, 0.11f}, 0.7f, 0.45f, 0.70f}},
  };
  for (const Named& entry : kTable) {
    if (name == entry.name) return entry.material;
  }
  return std::nullopt;
}

std::string MaterialDisplayName(const std::string& name) {
  static const std::pair<const char*, const char*> kNames[] = {
      {"aluminium", "aluminium 6061"},
      {"anodised_grey", "aluminium, grey anodised"},
      {"anodised_blue", "aluminium, blue anodised"},
      {"anodised_red", "aluminium, red anodised"},
      {"honeycomb", "aluminium honeycomb panel"},
      {"steel", "stainless steel"},
      {"brass", "brass"},
      {"rubber", "rubber / PTFE"},
      {"gold_mesh", "gold-plated Mo knit"},
  };
  for (const auto& [key, text] : kNames) {
    if (name == key) return text;
  }
  return name;
}

Eigen::Vector3d LinearToSrgb(const Eigen::Vector3f& linear) {
  Eigen::Vector3d srgb;
  for (int i = 0; i < 3; ++i) {
    const double c = std::clamp(static_cast<double>(linear[i]), 0.0, 1.0);
    srgb[i] = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  }
  return srgb;
}

Eigen::Vector3f SrgbToLinear(const Eigen::Vector3d& srgb) {
  Eigen::Vector3f linear;
  for (int i = 0; i < 3; ++i) {
    const double c = srgb[i];
    linear[i] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  return linear;
}

}  // namespace unfurl
