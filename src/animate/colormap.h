// The colour scale of the reflector's deviation: viridis (perceptually uniform, readable in grey
// and by the colour-blind), from 0 (on the design paraboloid) to 1 (the scale's top).
#pragma once

#include <Eigen/Core>
#include <array>

namespace unfurl {

// viridis at nine evenly spaced stops, sRGB 0..1 (matplotlib's table, every 32nd entry)
inline constexpr std::array<std::array<double, 3>, 9> kViridisSrgb = {{{0.267, 0.005, 0.329},
                                                                        {0.279, 0.175, 0.483},
                                                                        {0.230, 0.322, 0.546},
                                                                        {0.173, 0.449, 0.558},
                                                                        {0.128, 0.567, 0.551},
                                                                        {0.135, 0.659, 0.518},
                                                                        {0.267, 0.749, 0.441},
                                                                        {0.478, 0.821, 0.318},
                                                                        {0.993, 0.906, 0.144}}};

// sRGB 0..1 at t, clamped to [0, 1], interpolated between the stops
Eigen::Vector3d ViridisSrgb(double t);

// the same in linear light, for a mesh's per-vertex colours
Eigen::Vector3f DeviationColor(double t);

}  // namespace unfurl
