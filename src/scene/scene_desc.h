// What a scene file says, as plain data: every value keeps the file, line and column it came from
// so later stages can blame the right line. Produced by scene/scene_parser.h; no TOML types here.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/error.h"

namespace unfurl {

// A value and where it was written (or, for a default, the table that could have held it).
template <typename T>
struct Param {
  T value{};
  SourceLoc loc;
};

// [mechanism]: the thesis's six-bar (ch. 3, Fig. 3.2), lengths in mm, angles in degrees.
struct SixBarDesc {
  Param<std::string> type;  // "six_bar"
  Param<double> L0_mm, L1_mm, L2_mm, L4_mm, L5_mm;
  Param<double> C1_mm, C2_mm, C4_mm;
  Param<double> gamma_deg;
  Param<std::string> branch;  // "open" (the thesis's) or "crossed"
  SourceLoc loc;              // the [mechanism] header
};

// [drive]: one coordinate moved over t in [t_start_s, t_end_s]. With driver "theta1" (the thesis's
// MATLAB run) from theta1_start_deg by theta1_rate_deg_s * (t_end_s - t_start_s); with "x" (the
// slider, as the rope drives it) from x_start_mm by x_rate_mm_s * (t_end_s - t_start_s). The rate is
// the mean one: `profile` shapes the move (mechanism/drive.h), constant by default, and the
// timeline holds the antenna stowed for hold_stowed_s before and deployed for hold_deployed_s after.
struct DriveDesc {
  Param<std::string> driver;        // "theta1" or "x"
  Param<double> theta1_start_deg;
  Param<double> theta1_rate_deg_s;  // the thesis's 2*pi/40 rad/s = 9 deg/s
  Param<double> x_start_mm;
  Param<double> x_rate_mm_s;
  Param<double> t_start_s;
  Param<double> t_end_s;
  Param<double> sample_interval_s;  // `unfurl solve`'s samples: the MATLAB's 0.05 s
  Param<std::string> profile;       // "constant", "trapezoid", "s_curve" or "stepper"
  Param<double> accel_fraction;     // trapezoid, s_curve: share of the move speeding up, (0, 0.5]
  Param<int> steps;                 // stepper: equal steps over the move
  Param<double> hold_stowed_s;
  Param<double> hold_deployed_s;
  SourceLoc loc;
};

// [layout]: where the ribs' six-bars sit in the hub. Each rib's mechanism lies in its radial plane;
// the thesis frame (p1 at the origin, +x toward the antenna's axis, +y up) is placed with p1 at
// radius p1_radius_mm and height p1_height_mm above the base plate's top.
struct LayoutDesc {
  Param<int> ribs;
  Param<double> p1_radius_mm;
  Param<double> p1_height_mm;
  Param<double> azimuth0_deg;  // azimuth of rib 0's radial plane, from world +x toward +y
  SourceLoc loc;
};

// [load]: the rib's weight for the statics of `unfurl solve` (thesis §3.6): a point mass on the
// rocker, gravity along -y of the thesis frame (the antenna's axis vertical) or off (zero g).
struct LoadDesc {
  Param<bool> gravity;
  Param<double> rib_mass_kg;
  Param<double> rib_cg_mm;      // the centre of mass's distance from the hinge p6
  Param<double> rib_cg_angle_deg;  // its direction from the rocker line p6 -> p5
  Param<double> g_m_s2;
  SourceLoc loc;
};

// [rope]: the rope-pulley base (thesis App. A.2, docs/rope-pulley.md); only when the table is given.
struct RopeDesc {
  bool present = false;
  Param<double> fixed_radius_mm;          // the hub's fixed pulleys' distance from the axis
  Param<double> fixed_pulley_radius_mm;
  Param<double> slider_pulley_radius_mm;
  Param<double> slider_pulley_offset_mm;  // the slider pulley's axle outward of the pin p3
  Param<double> drum_radius_mm;
  SourceLoc loc;
};

// [[ring_perturbation]]: one fabrication error on one joint of the seven-bar ring (issue: tolerances)
struct RingPerturbationDesc {
  Param<std::string> joint;               // e.g. "loop3_u1" (docs/seven-bar.md names them)
  Param<std::string> kind;                // "axis_tilt" (amount in deg) or "point_shift" (mm)
  Param<Eigen::Vector3d> direction;       // in the joint's frame
  Param<double> amount;
  SourceLoc loc;
};

// [ring]: the seven-bar spatial ring between neighbouring ribs (thesis ch. 4, docs/seven-bar.md);
// only when the table is given. The ribs follow the six-bar; the ring is solved alongside.
struct RingDesc {
  bool present = false;
  Param<double> mount_distance_mm;  // the U joints' distance from the rib hinge, along the rib
  Param<double> mount_height_mm;    // and off the rib's line in its plane
  Param<double> mount_offset_mm;    // and off the rib's plane
  Param<double> stroke_min_mm;
  Param<double> stroke_max_mm;
  Param<int> mobility;              // what the ring's Jacobian rank must show; `check` fails otherwise
  // how the slider is drawn: a telescope of this many stages, each this long (ring_* parts)
  Param<int> telescope_stages;
  Param<double> stage_length_mm;
  std::vector<RingPerturbationDesc> perturbations;
  SourceLoc loc;
};

// [release]: the torsion-spring release of thesis ch. 5 (mechanism type "torsion_spring"): ribs
// hinged on the hub, each opened by its spring and held back by a rope the motor pays out, latched
// when deployed. Defaults: src/mechanism/torsion_release.h, docs/torsion-spring.md.
struct ReleaseDesc {
  Param<double> hinge_radius_mm, hinge_height_mm;  // where the hinges sit (drawing and rope)
  Param<double> stowed_deg, deployed_deg;          // the rib's elevation above the radial line
  Param<double> rib_mass_kg, rib_cg_mm, rib_inertia_kgmm2;
  // the rib's mass properties from its meshes instead: these [[part]]s (on body release_rib), each
  // of this density; an open mesh falls back to the three numbers above, with a warning
  Param<std::vector<std::string>> rib_mass_parts;
  Param<std::vector<double>> rib_densities_g_cm3;
  Param<double> spring_wire_mm, spring_coil_mm, spring_turns, spring_arm_mm, spring_free_angle_deg;
  Param<double> spring_E_MPa;
  Param<double> damping_Nmm_s_rad, friction_Nmm;
  Param<bool> gravity;
  Param<double> rope_attach_mm, pulley_height_mm, rope_EA_N, rope_breaking_N;
  Param<std::vector<double>> rope_offsets_mm;  // per rib, the rope this much longer; missing: 0
  Param<std::string> motor;                    // "constant", "trapezoid" or "stepper"
  Param<double> motor_speed_mm_s, motor_accel_mm_s2, motor_total_mm, drum_radius_mm, step_deg, pulse_hz;
  Param<double> t_release_s, t_end_s, sample_dt_s;
  SourceLoc loc;
};

// [reflector]: the knit mesh between the ribs (issue: reflector surface, docs/surface-accuracy.md);
// only when the table is given. Its design paraboloid z = r^2 / (4 F) about the axis (W's z) has
// its vertex at vertex_height_mm; each rib carries the mesh along the curve where its radial plane
// meets the paraboloid with the antenna deployed, from inner_radius_mm to rim_radius_mm.
struct ReflectorDesc {
  bool present = false;
  Param<double> focal_length_mm;
  Param<double> vertex_height_mm;
  Param<double> inner_radius_mm;
  Param<double> rim_radius_mm;
  Param<double> edge_sample_mm;          // spacing of the attachment points along each rib
  Param<double> max_pleat_amplitude_mm;  // how far the gathered folds may stand off their chord
  Param<double> rib_half_thickness_mm;   // the folds keep clear of the ribs' panels
  Param<std::string> material;           // a built-in material; "gold_mesh" by default
  Param<double> frequency_GHz;           // for `check`'s Ruze loss and gain
  Param<double> aperture_efficiency;
  // instead of the generated gores, the user's own: one deployed gore (mm, in W) between rib
  // gore_index and the next, bound to the gore grid and deformed with it on every gore
  Param<std::string> gore_file;
  std::string gore_resolved_path;  // filled by the parser; empty when no gore_file
  Param<int> gore_index;
  Param<bool> color_by_deviation;        // draw the mesh coloured by its axial deviation
  Param<double> deviation_range_mm;      // the colour scale's top; 0: the deployed mesh's peak
  SourceLoc loc;
};

// [[part]]: one mesh file (or one node of it) riding on one body. Per-rib bodies make one instance
// per rib.
struct PartDesc {
  Param<std::string> name;
  Param<std::string> file;      // as written; resolved against the scene file's folder
  std::string resolved_path;    // filled by the parser
  Param<std::string> node;      // a node of the file: only its subtree, in its frame; "" the whole file
  Param<std::string> units{"mm", {}};  // the file's length unit: "mm", "cm", "m" or "in"
  double mm_per_unit = 1.0;            // filled by the parser from units
  Param<double> crease_deg{30.0, {}};  // for the normals generated where the file has none, and STL's
  Param<std::string> body;      // hub, bay, bell_crank, link_L2, slider, link_L4, rocker
  Param<std::string> material;  // a built-in material name (animate/materials.h)
  Param<Eigen::Vector3d> color; // optional override, sRGB 0..1; has_color says if given
  bool has_color = false;
  Param<Eigen::Vector3d> translate_mm;  // mount: X_BM = translate * rotate (xyz Euler, degrees)
  Param<Eigen::Vector3d> rotate_deg;
  SourceLoc loc;  // the [[part]] header
};

// [[view.keyframe]]: where a view's camera is at one instant. Either by angles about the antenna
// (azimuth_deg, elevation_deg, distance: a factor on the framed distance) or placed by hand
// (position_mm, target_mm, up); one kind for all of a view's keyframes.
struct KeyframeDesc {
  Param<double> t_s;           // the drive's time; `at` (share of the animation, 0..1) sets it too
  bool has_angles = false;     // azimuth_deg / elevation_deg / distance given
  Param<double> azimuth_deg, elevation_deg, distance;
  bool has_position = false;   // position_mm given (then target_mm and up)
  Param<Eigen::Vector3d> position_mm, target_mm, up;
  SourceLoc loc;               // the [[view.keyframe]] header
};

// [[view]]: a named camera looking at the antenna's centre, framed automatically.
struct ViewDesc {
  Param<std::string> name;
  Param<double> azimuth_deg;    // from world +x toward +y
  Param<double> elevation_deg;  // above the base plate's plane
  Param<double> fov_deg;        // vertical field of view (perspective)
  Param<std::string> projection;  // "perspective" or "orthographic"
  // a camera placed by hand instead of azimuth and elevation: eye, the point looked at and the up
  // direction, W mm (perspective: exactly there; orthographic: the direction, framed automatically)
  bool has_position = false;
  Param<Eigen::Vector3d> position_mm, target_mm, up;
  Param<bool> feature_lines;    // silhouettes, creases and open edges drawn dark, as CAD drawings
  Param<bool> caption;          // the title, time and deployed share at the bottom-left
  Param<bool> scale_bar;        // a bar of a nice length in mm, true at the camera target's depth
  Param<bool> legend;           // a box of the materials drawn (or the scene's [[legend]] entries)
  // a moving camera (animate/camera_path.h): turned about the antenna's axis by orbit_deg over the
  // animation and its distance scaled from 1 to dolly_to; or through keyframes
  Param<double> orbit_deg;
  Param<double> dolly_to;
  std::vector<KeyframeDesc> keyframes;  // in time order (the parser checks)
  // what the view draws: `show` only the things it names, or `hide` all but those (not both;
  // neither: everything). A name is a [[part]]'s, or "reflector" (the knit mesh) or "ropes" (the
  // rope loop, or a torsion-spring scene's ropes); the parser checks every one. `ribs`, when not
  // empty, keeps the per-rib parts and ropes to these rib instances (a ring loop k to views
  // holding both its ribs, k and k + 1); the parts fixed once on the hub are not per rib.
  std::vector<Param<std::string>> show, hide;
  std::vector<Param<int>> ribs;
  std::vector<Param<std::string>> every_rib;  // names drawn on every rib, whatever `ribs` says
  // per name, its own instances instead of `ribs`: rib indices, or a ring part's loops
  struct PartRibs {
    Param<std::string> name;
    std::vector<Param<int>> ribs;
  };
  std::vector<PartRibs> ribs_of;
  // what an automatic camera frames (a close-up): the deployment fractions it holds the drawing at
  // (empty: 0, 0.25, 0.5, 0.75 and 1) and the things it holds (empty: all the view draws; the rest
  // may run out of the picture)
  std::vector<Param<double>> frame_at;
  std::vector<Param<std::string>> frame_on;
  // a view for [[figure]]s alone (a close-up): `render` draws its figures, and no frames, video or
  // stowed / half / deployed figures of it
  Param<bool> figures_only;
  SourceLoc loc;
};

// [[label]]: a text with a leader line to a point of the antenna, drawn on the views it names.
// [[figure]]: a named picture for a report, as the thesis numbers its figures: one view at one
// deployment fraction, written as figures/<name>.png by `render` and drawn alone by
// `still --figure NAME`.
struct FigureDesc {
  Param<std::string> name;  // file-name safe, unique
  Param<std::string> view;  // a [[view]]'s name; the first view when absent
  Param<double> at;         // deployment fraction 0..1, as `still --at`
  Param<std::string> title; // what it shows (for the README's table and the manifest)
  SourceLoc loc;
};

struct LabelDesc {
  Param<std::string> text;
  // the anchor: a point of a part (in its mesh frame M, mm; the centre of its bounds when absent)
  // on rib instance `rib` of a per-rib part; for part "reflector", the deployed mesh's vertex
  // nearest point_mm (W), followed as it folds; with no part, point_mm is a world point
  Param<std::string> part;
  Param<int> rib;
  bool has_point = false;
  Param<Eigen::Vector3d> point_mm;
  Param<std::vector<std::string>> views;  // empty: every view
  SourceLoc loc;
};

// [[legend]]: the scene's own legend entries, replacing the materials' list
struct LegendEntryDesc {
  Param<std::string> text;
  Param<Eigen::Vector3d> color;  // sRGB 0..1
  SourceLoc loc;
};

// [[composite]]: an animation whose frames put a view beside (or above) plots of the scene's data
// whose cursor follows the frame's time, under a title strip with the time and how far the ribs
// have opened; written as frames/<name>_NNNNN.png and video/<name>.mp4 by `render`.
// [[composite.plot]]: one plot of the panel, columns of `unfurl solve`'s CSV.
struct CompositePlotDesc {
  Param<std::string> x;                 // a column of the scene's data; "t_s" by default
  Param<std::vector<std::string>> y;    // one or more columns, of one unit
  Param<std::string> title;             // above the plot; empty: none
  Param<std::string> y_label;           // the y axis's label without its unit; empty: from the columns
  SourceLoc loc;
};

struct CompositeDesc {
  Param<std::string> name;     // file-name safe, unique among views and composites
  Param<std::string> view;     // a [[view]]'s name; the first view when absent
  Param<std::string> layout;   // "right": plots in a column right of the view; "below": in a row under it
  Param<double> plot_share;    // the share of the width ("right") or height ("below") the plots take
  Param<std::string> title;    // the title strip's text; empty: the scene's title
  std::vector<CompositePlotDesc> plots;  // at least one
  SourceLoc loc;
};

// [render]: defaults for `unfurl render`; the command line overrides them.
struct RenderDesc {
  Param<int> width;
  Param<int> height;
  Param<int> frames;
  Param<int> msaa;
  Param<int> png_level;  // zlib level of the PNG frames, 0..9 (1, no filter: the fastest)
  Param<double> fps;          // > 0: frames from the timeline's duration at this rate; 0: `frames`
  Param<std::string> video;   // "mp4", "gif" or "none"
  Param<Eigen::Vector3d> background_top;     // sRGB 0..1
  Param<Eigen::Vector3d> background_bottom;  // sRGB 0..1
  SourceLoc loc;
};

struct SceneDesc {
  std::string path;  // the scene file as given
  std::string dir;   // its folder, for resolving part files
  Param<std::string> name;   // [scene] name: names the output folder out/<name>/
  Param<std::string> title;  // [scene] title
  SixBarDesc mechanism;
  DriveDesc drive;
  LayoutDesc layout;
  LoadDesc load;
  RopeDesc rope;
  RingDesc ring;
  ReleaseDesc release;
  ReflectorDesc reflector;
  std::vector<PartDesc> parts;
  std::vector<ViewDesc> views;
  std::vector<LabelDesc> labels;
  std::vector<FigureDesc> figures;
  std::vector<LegendEntryDesc> legend;
  std::vector<CompositeDesc> composites;
  RenderDesc render;
};

}  // namespace unfurl
