// Composite frames ([[composite]]): a view of the antenna beside or above plots of the scene's data
// whose cursor follows the frame's time, under a title strip, like the MATLAB animation of the
// thesis's App. A.3 with the linkage above and its plots beside it.
//
// The data is the table `unfurl solve` writes (DataTable); a plot names its columns. The app
// renders the view at ViewWidth() x ViewHeight() and hands it to Compose, which lays out the rest.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "plot/plot.h"
#include "scene/scene_desc.h"

namespace unfurl {

// The scene's data over time, one row a sample, as `unfurl solve` writes it. Column 0 is t_s.
struct DataTable {
  std::vector<std::string> columns;  // "t_s", "theta1_deg", "rope0_N", ...
  std::vector<int> digits;           // the decimals each column is written with
  std::vector<std::vector<double>> rows;

  int Column(const std::string& name) const;  // its index, or -1
  // "t_s,theta1_deg,...\n" then a line a row, "\n" line ends
  std::string Csv() const;
};

// What a column holds and in what unit, from its name: "theta1_deg" is {"θ₁", "°"}, "x_dot_mm_s"
// {"ẋ", "mm/s"}, "rope3_N" {"rope 3 tension", "N"}, "rib0_deg" {"rib 0", "°"}. A name it does not
// know keeps its words: "ring_out_of_step_deg" is {"ring out of step", "°"}.
struct ColumnMeaning {
  std::string quantity;  // UTF-8, precomposed (plot.h's Axis says why)
  std::string unit;      // "" for a pure number
};
ColumnMeaning MeaningOfColumn(const std::string& column);

// Whether `text` matches `pattern`, where each '*' stands for any run of characters (none
// included) and every other character for itself. Iterative (two pointers and the last '*'), so a
// pattern of any length uses no stack and no regex; O(pattern * text) at worst.
bool GlobMatch(std::string_view pattern, std::string_view text);

// The columns a plot's y names: each as given, or, with '*' in it, every column it matches in
// table order ("rib*_deg": rib0_deg, rib1_deg, ...). Throws InputError at `loc` for a name or
// pattern that matches no column, naming the nearest column.
std::vector<std::string> ExpandColumns(const std::vector<std::string>& names, const DataTable& table,
                                       const SourceLoc& loc, const std::string& what);

// A picture too small for a composite's plots beside its view: the render draws the rest and
// warns (a thumbnail has no room for plots), where a bad column is an error.
class CompositeTooSmall : public InputError {
 public:
  using InputError::InputError;
};

// One composite's layout at a picture size, and the plots it draws.
class CompositeFrame {
 public:
  // Checks each plot's columns against `table` and that each plot's y columns share one unit.
  // Throws InputError at the plot's line: "composite 'NAME': plot 2: y: no column 'theta9_deg' in
  // this scene's data; did you mean 'theta1_deg'?; ...". Then lays out the picture: throws
  // CompositeTooSmall at the composite's line when a plot's labels do not fit its panel.
  CompositeFrame(const CompositeDesc& desc, const DataTable& table, std::string scene_title, int width, int height);

  int ViewWidth() const { return view_w_; }
  int ViewHeight() const { return view_h_; }

  // The picture at `t_s`: `view` (ViewWidth() x ViewHeight()) in its place, each plot with its
  // cursor at the data's x at t_s, and the title strip with `when` ("t = 4.00 s · 50 % deployed")
  // at its right. Deterministic. Throws SystemError if Cairo fails (memory).
  void Compose(const Image& view, double t_s, const std::string& when, Image* out) const;

  // The plot `index` as drawn at t_s. Against time: every line whole and a cursor at t_s. Against
  // another column (which may run back and forth, as ẋ does): each line faded, and drawn in full
  // colour as far as t_s, so the line grows as the frames go.
  PlotSpec PlotAt(std::size_t index, double t_s) const;

 private:
  struct Panel {
    PlotSpec spec;  // the whole data, without its cursor
    int x_column = 0;
    std::vector<int> y_columns;
    int x = 0, y = 0;  // the panel's top-left corner in the picture
  };
  double XAt(int column, double t_s) const;

  const DataTable* table_;
  std::string title_;
  int width_, height_;
  int strip_h_ = 0;
  int view_x_ = 0, view_y_ = 0, view_w_ = 0, view_h_ = 0;
  std::vector<Panel> panels_;
};

}  // namespace unfurl
