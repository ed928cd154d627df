// The plots and mechanism diagrams a scene's `unfurl plot` and `unfurl render` write: each plot and
// diagram as a spec by name, and all of them as PNG, SVG and CSV file bytes with their manifest meta.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "animate/antenna_animation.h"
#include "plot/diagram.h"
#include "plot/plot.h"
#include "scene/scene_desc.h"

namespace unfurl {

// One file of a scene's plots: its path under the output folder, its bytes and its manifest meta
// (JSON fields: kind "plot", "diagram" or "data", and the plot's name).
struct PlotFile {
  std::string path;
  std::vector<std::uint8_t> bytes;
  std::string meta;
};

// A scene's plots and diagrams as files, plots/<name>.png|.svg and data/<name>.csv, in the order of
// ScenePlotNames then SceneDiagramNames; `count` is how many plots and diagrams. Deterministic.
// Throws InputError at the scene's line for a motion that cannot be sampled (a rope that cannot be
// routed, a ring that does not close), and as RenderPlotPng / RenderDiagramPng.
std::vector<PlotFile> PlotFiles(const SceneDesc& scene, const AntennaAnimation& animation, std::size_t* count);

// The names of the plots (then the diagrams) PlotFiles writes for the scene, in its order.
std::vector<std::string> ScenePlotNames(const SceneDesc& scene, const AntennaAnimation& animation);
std::vector<std::string> SceneDiagramNames(const SceneDesc& scene, const AntennaAnimation& animation);

// One plot of the scene by its name (ScenePlotNames), as PlotFiles draws it, to redraw with a
// cursor_x or at another size; nullopt for a name the scene does not plot. It builds every plot of
// the scene (the ring's solve too), so for a cursor that moves call it once and change cursor_x.
// Throws as PlotFiles.
std::optional<PlotSpec> ScenePlotSpec(const SceneDesc& scene, const AntennaAnimation& animation,
                                      const std::string& name);

// One diagram of the scene by its name (SceneDiagramNames); nullopt for a name it does not draw.
// Throws as PlotFiles.
std::optional<DiagramSpec> SceneDiagramSpec(const SceneDesc& scene, const AntennaAnimation& animation,
                                            const std::string& name);

}  // namespace unfurl
