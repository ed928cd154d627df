// A scene's motion sampled as `solve` and `plot` sample it: the instants, the rib's load, the rope
// and the seven-bar ring at an instant, with failures blamed on the scene's lines.
#pragma once

#include <string>
#include <vector>

#include "animate/antenna_animation.h"
#include "app/composite.h"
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

// The scene's data as `unfurl solve` writes it, and the composites plot: for a torsion-spring
// release, per sample t_s, payout_mm and per rib its angle, rate, rope tension, spring torque,
// energy and whether it is latched (at the release's own samples; `times` unused); otherwise the
// six-bar's pose, rates and statics at `times`, the rope's loop and the seven-bar ring's ribs.
// With `rates_from_inside`, the rates at the move's first and last instants are its limits from
// inside the move (as the plots draw them, app/plot_files.cpp), not the holds' zero: a
// constant-rate drive starts and stops at once, and a line that drops to zero within one sample is
// no motion the mechanism makes.
DataTable SceneData(const SceneDesc& scene, const AntennaAnimation& animation, const std::vector<double>& times,
                    bool rates_from_inside = false);

}  // namespace unfurl
