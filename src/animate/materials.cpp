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
  // Metals are metallic = 1 with base colour = their normal-incidence reflectance F0 (linear
  // light); dielectrics metallic = 0 with base colour = their diffuse albedo (the shader gives
  // them F0 = 0.04). Roughness is perceptual (GGX alpha = roughness^2), judged from the finish.
  static const Named kTable[] = {
      // 6061-T6, machined: aluminium's F0 (0.913, 0.922, 0.924) from its optical constants
      // (Rakic 1995, as tabulated by Hoffman, "Physics and Math of Shading", SIGGRAPH 2015)
      {"aluminium", {{0.91f, 0.92f, 0.92f}, 1.0f, 0.38f}},
      // anodised: a dyed porous oxide over the metal, approximated as half metallic
      {"anodised_grey", {{0.16f, 0.17f, 0.18f}, 0.5f, 0.45f}},
      {"anodised_blue", {{0.05f, 0.15f, 0.50f}, 0.5f, 0.38f}},
      {"anodised_red", {{0.50f, 0.05f, 0.04f}, 0.5f, 0.38f}},
      // honeycomb sandwich panel: painted face sheets, a warm off-white matte dielectric
      {"honeycomb", {{0.70f, 0.68f, 0.62f}, 0.0f, 0.65f}},
      // plain carbon steel: iron's F0 (0.562, 0.565, 0.578), same source as aluminium
      {"steel", {{0.56f, 0.57f, 0.58f}, 1.0f, 0.28f}},
      // CuZn37: F0 after Hoffman's brass (0.910, 0.778, 0.423), a little deeper for the alloy
      {"brass", {{0.91f, 0.70f, 0.35f}, 1.0f, 0.30f}},
      {"rubber", {{0.02f, 0.02f, 0.02f}, 0.0f, 0.90f}},
      // gold-plated molybdenum knit (§5.5): gold's reflectance, rough from the wires' scatter,
      // and see-through: the knit's open loops pass part of the light. Its tricot loops are about
      // 2.5 mm (25-30 um wire), drawn as a weave close up (Material::knit_pitch_mm)
      {"gold_mesh", {{0.62f, 0.40f, 0.11f}, 0.7f, 0.45f, 0.70f, false, 2.5f}},
      // austenitic stainless (304/316), 2B or machined: measured normal reflectance about 0.55 to
      // 0.60 across the visible (Karlsson and Ribbing, J. Appl. Phys. 53, 1982), a little warmer
      // than iron from its chromium and nickel; a satin finish
      {"stainless_steel", {{0.57f, 0.56f, 0.54f}, 1.0f, 0.32f}},
      // AISI 52100 bearing steel, polished (balls and races, Ra about 0.02 um): iron's F0, nearly a
      // mirror (roughness kept above 0.1 so the key light's highlight is not a sub-pixel point)
      {"bearing_steel", {{0.56f, 0.57f, 0.58f}, 1.0f, 0.12f}},
      // music wire (ASTM A228), blued and oiled: the surface is a thin magnetite film; Fe3O4's
      // n = 2.4, k = 0.6 near 550 nm give R = ((n-1)^2 + k^2) / ((n+1)^2 + k^2) = 0.19, tinted
      // blue by the film's interference; the oil makes it glossier than bare oxide
      {"spring_steel", {{0.15f, 0.16f, 0.21f}, 1.0f, 0.30f}},
      // PTFE (Teflon), machined: white, diffuse albedo about 0.85 (sintered PTFE reaches 0.99 as
      // Spectralon; a machined bush is less); n = 1.35 makes its F0 0.02, below the shader's 0.04
      {"ptfe", {{0.85f, 0.85f, 0.83f}, 0.0f, 0.60f}},
      // unbleached cotton cord: off-white (sRGB 0.86, 0.81, 0.70, the ropes' colour since they
      // were first drawn; undyed cotton's diffuse reflectance is about 0.6 to 0.7), very rough
      {"cotton_rope", {{0.711f, 0.621f, 0.448f}, 0.0f, 0.90f}},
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
      {"steel", "steel"},
      {"stainless_steel", "stainless steel"},
      {"bearing_steel", "bearing steel 52100"},
      {"spring_steel", "spring steel, blued"},
      {"brass", "brass"},
      {"rubber", "rubber"},
      {"ptfe", "PTFE (Teflon)"},
      {"cotton_rope", "cotton rope"},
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
