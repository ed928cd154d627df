// Reads a scene file (TOML) into a SceneDesc: checks every key, type and range, fills defaults,
// and keeps each value's file:line:column. No TOML types leak out of this header.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "scene/scene_desc.h"

namespace unfurl {

// The built-in material names a [[part]] may use, in the order they are documented.
inline constexpr std::array<std::string_view, 14> kMaterialNames = {
    "aluminium",       "anodised_grey", "anodised_blue", "anodised_red", "honeycomb",
    "steel",           "brass",         "rubber",        "gold_mesh",    "stainless_steel",
    "bearing_steel",   "spring_steel",  "ptfe",          "cotton_rope"};

// The bodies a [[part]] may ride on: the six-bar's (thesis Fig. 3.2; "bay" is the per-rib fixed
// frame), and the seven-bar ring's, one set a loop (docs/seven-bar.md; they need a [ring] table).
inline constexpr std::array<std::string_view, 7> kSixBarBodyNames = {
    "hub", "bay", "bell_crank", "link_L2", "slider", "link_L4", "rocker"};
inline constexpr std::array<std::string_view, 5> kRingBodyNames = {
    "ring_cross_a", "ring_housing", "ring_stage", "ring_rod", "ring_cross_b"};
// the torsion-spring release's (thesis ch. 5): per rib, fixed at the hinge and turning about it
// The torsion-spring release's per-rib bodies: the fixed bay, the rib, and the spring wound
// between them (its free-state mesh twisted by the rib's wind-up, animate/spring_twist.h).
inline constexpr std::array<std::string_view, 3> kReleaseBodyNames = {"release_bay", "release_rib",
                                                                      "release_spring"};

// Reads and parses the scene file at `path` (relative to the working directory or absolute).
// Part files are resolved against the scene file's folder. Does not check that mesh files exist.
// Throws InputError if the file cannot be read or its contents are invalid (see ParseScene).
SceneDesc LoadScene(const std::string& path);

// Parses scene text; `path` names the file in messages and gives the folder that part files are
// resolved against (it is not opened). Throws InputError "path:line:col: error: ..." for malformed
// TOML, unknown keys (nearest valid key suggested), wrong types and out-of-range values.
SceneDesc ParseScene(std::string_view text, const std::string& path);

}  // namespace unfurl
