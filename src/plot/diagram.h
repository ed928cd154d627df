// Line drawings of planar linkages as plain data in, file bytes out (PNG, SVG, CSV): links, joints,
// ground, sliders, pulleys, joint axes, angle arcs and dimension lines, for the thesis's Figs 3.1,
// 3.2, 4.1, A.1, A.2.
// Knows points and labels, no mechanism: the app builds the description from a solved pose.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

// How a line, circle or arc is stroked.
enum class DiagramStroke {
  kLink,    // a link: thick, dark
  kThin,    // a pulley, a guide: medium, dark
  kDashed,  // a construction line (ground link, reference direction): thin, grey, dashed
  kRope,    // a rope: medium, blue
  kAxis,    // a joint's axis (a centre line): thin, dark, dash-dot
};

// A straight line from a to b, mm in the drawing's frame (+y up), with an optional label placed
// beside its middle, clear of other lines (UTF-8, precomposed subscripts: "L₀").
struct DiagramLine {
  Eigen::Vector2d a_mm = Eigen::Vector2d::Zero(), b_mm = Eigen::Vector2d::Zero();
  DiagramStroke stroke = DiagramStroke::kLink;
  std::string label;
};

// A filled polygon under the links (a rigid plate such as a bell crank), light grey.
struct DiagramPlate {
  std::vector<Eigen::Vector2d> points_mm;
};

// A pin joint: a small open circle with its label beside it (a revolute's axis in the drawing's
// plane: a kAxis line through it). A ground joint also gets the ground
// symbol (a triangle to a hatched base) on the side `ground_direction_rad` (from +x, ccw) points to.
struct DiagramJoint {
  Eigen::Vector2d p_mm = Eigen::Vector2d::Zero();
  std::string label;
  bool ground = false;
  double ground_direction_rad = -1.5707963267948966;  // below
};

// A slider block centred on p, its sides along `direction_rad`, on a guide from guide_a to guide_b
// hatched on the guide's right-hand side (below, for a guide along +x) when the guide is ground;
// a guide on a moving link (`ground` false) is drawn as a link, unhatched.
struct DiagramSlider {
  Eigen::Vector2d p_mm = Eigen::Vector2d::Zero();
  double direction_rad = 0;
  double length_mm = 30, height_mm = 16;
  Eigen::Vector2d guide_a_mm = Eigen::Vector2d::Zero(), guide_b_mm = Eigen::Vector2d::Zero();
  std::string label;
  bool ground = true;
};

// A circle (a pulley, a hub's outline) with an optional label beside it.
struct DiagramCircle {
  Eigen::Vector2d centre_mm = Eigen::Vector2d::Zero();
  double radius_mm = 1;
  DiagramStroke stroke = DiagramStroke::kThin;
  std::string label;
  bool centre_dot = false;  // a small dot at the centre (an axle)
};

// An arc of a circle, counter-clockwise from from_rad to to_rad (a rope's wrap on a pulley).
struct DiagramArc {
  Eigen::Vector2d centre_mm = Eigen::Vector2d::Zero();
  double radius_mm = 1, from_rad = 0, to_rad = 0;
  DiagramStroke stroke = DiagramStroke::kRope;
};

// An angle marked at a vertex: a thin arc of radius_mm counter-clockwise from from_rad to to_rad
// with an arrowhead at its end, and its label outside the arc's middle.
struct DiagramAngle {
  Eigen::Vector2d vertex_mm = Eigen::Vector2d::Zero();
  double from_rad = 0, to_rad = 0;
  double radius_mm = 20;
  std::string label;
};

// An aligned dimension of the distance a to b: extension lines from a and b to a dimension line
// offset_mm to the left of a -> b (negative: to the right), arrowheads at both ends, the text beside
// its middle.
struct DiagramDimension {
  Eigen::Vector2d a_mm = Eigen::Vector2d::Zero(), b_mm = Eigen::Vector2d::Zero();
  double offset_mm = 15;
  std::string text;
};

// Free text near a point, placed clear of lines.
struct DiagramText {
  Eigen::Vector2d p_mm = Eigen::Vector2d::Zero();
  std::string text;
};

struct DiagramSpec {
  std::string title;  // drawn above the drawing and in the SVG's <title>
  std::vector<DiagramPlate> plates;
  std::vector<DiagramLine> lines;
  std::vector<DiagramCircle> circles;
  std::vector<DiagramArc> arcs;
  std::vector<DiagramSlider> sliders;
  std::vector<DiagramJoint> joints;
  std::vector<DiagramAngle> angles;
  std::vector<DiagramDimension> dimensions;
  std::vector<DiagramText> texts;
  int width_px = 960, height_px = 720;  // the PNG's size; the SVG has the same size in pt
  double margin_px = 40;                 // picture edge (or title) to the drawing's extent
};

// How the drawing's mm map to pixels: one scale for both axes, y flipped, the extent of every line,
// circle, slider and dimension centred in the picture below the title. Pixel (i, j) covers
// [i, i + 1) x [j, j + 1), origin top-left.
struct DiagramLayout {
  int width_px = 0, height_px = 0;
  double px_per_mm = 1;
  double origin_x_px = 0, origin_y_px = 0;  // where (0, 0) mm falls
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& p_mm) const {
    return {origin_x_px + p_mm.x() * px_per_mm, origin_y_px - p_mm.y() * px_per_mm};
  }
};

// The layout RenderDiagramPng and RenderDiagramSvg draw. Throws as RenderDiagramPng.
DiagramLayout ComputeDiagramLayout(const DiagramSpec& spec);

// The drawing as PNG bytes, 8-bit RGBA, white background; the same spec gives the same bytes.
// Throws InputError "diagram '<title>': <what>" for nothing to draw, a coordinate or radius that is
// not finite (or a radius <= 0), a size outside 64..8192 px, or margins that leave no room; throws
// SystemError "diagram '<title>': error: cairo: <cairo's text>" if Cairo fails.
std::vector<std::uint8_t> RenderDiagramPng(const DiagramSpec& spec);

// The drawing as an SVG 1.1 document, width_px x height_px pt, text as glyph outlines; the title in
// <title> and every label's text in <desc>, for search. Deterministic. Throws as RenderDiagramPng.
std::string RenderDiagramSvg(const DiagramSpec& spec);

// A label as drawn: its text and its box, pixels (origin top-left, y down).
struct DiagramLabelBox {
  std::string text;
  double x0_px = 0, y0_px = 0, x1_px = 0, y1_px = 0;
};

// Where RenderDiagramPng puts things, pixels, for checks that labels and symbols keep clear of one
// another: every label's box (joints' first, then circles', lines', sliders', angles', dimensions',
// texts'), each slider block's corners, each ground joint's symbol (the points of its triangle,
// base and hatching, in the order of the joints), and each angle's arc (points along it).
struct DiagramPlacement {
  DiagramLayout layout;
  std::vector<DiagramLabelBox> labels;
  std::vector<std::vector<Eigen::Vector2d>> slider_blocks_px;
  std::vector<std::vector<Eigen::Vector2d>> ground_symbols_px;
  std::vector<std::vector<Eigen::Vector2d>> angle_arcs_px;
};

// The placement RenderDiagramPng draws. Throws as RenderDiagramPng.
DiagramPlacement PlaceDiagram(const DiagramSpec& spec);

// The labelled points behind the drawing as CSV ("label,x_mm,y_mm"): joints, then sliders, then
// labelled circles' centres, numbers as FormatShortest writes them. Throws as RenderDiagramPng.
std::string DiagramCsv(const DiagramSpec& spec);

}  // namespace unfurl
