// A scene's motion sampled as `solve` and `plot` sample it: the instants, the rib's load, the rope
// and the seven-bar ring at an instant, with failures blamed on the scene's lines.
#pragma once

#include <string>
#include <vector>

#include "animate/antenna_animation.h"
#include "mechanism/rope_pulley.h"
#include "mechanism/seven_bar_ring.h"
#include "mechanism/six_bar_statics.h"
#include "scene/scene_desc.h"

namespace unfurl {

// `value` with `digits` digits after the point (printf %.*f), for messages; a value that rounds
// to zero prints as 0, never -0.
std::string Fixed(double value, int digits);

// The scene's [load] as the statics' rib.
RibLoad RibLoadOf(const SceneDesc& scene);

// The instants `solve` and `plot` sample (s): every [drive] sample_interval_s from the drive's
// start, the last one at its end.
std::vector<double> SceneSampleTimes(const SceneDesc& scene, const AntennaAnimation& animation);

// The rope at time t_s. Throws InputError at the [rope] line, with the instant, for a routing that
// fails (a slider past its fixed pulleys, pulleys that touch). Precondition: the scene has a [rope].
RopeState RopeStateAt(const SceneDesc& scene, const AntennaAnimation& animation, double t_s);

// The ring solved at the given instants (s), with the scene's perturbations (the ring then opened
// at rib 0, docs/seven-bar.md). Throws InputError at the [ring] line (or the perturbation's) for a
// design that cannot work. Precondition: animation.ring() is set.
RingRun SolveRing(const SceneDesc& scene, const AntennaAnimation& animation, const std::vector<double>& times);

}  // namespace unfurl
