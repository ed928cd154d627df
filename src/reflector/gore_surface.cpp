// Gore surfaces between ribs: ruled when taut, half-sine pleats of exact arc length when gathered.
// Construction and its clearance argument: docs/surface-accuracy.md, "Gores".
#include "reflector/gore_surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTiny = 1e-9;  // mm: chords and vectors shorter than this have no direction

// A rib's plane and, at each of its points, its edge's tangent and in-plane normal.
struct RibFrame {
  Eigen::Vector3d n_W;                 // the plane's normal, axis x radial
  std::vector<Eigen::Vector3d> t_W;    // unit tangent of the edge, hub to tip
  std::vector<Eigen::Vector3d> up_W;   // unit, in the plane, normal to the edge, to the focus side
};

std::string Fmt(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

[[noreturn]] void Fail(const SourceLoc& loc, const std::string& message) {
  throw InputError(loc, "gore surface: " + message);
}

bool Finite(const Eigen::Vector3d& p) { return p.allFinite(); }

void CheckOptions(const GoreSurfaceOptions& o, const SourceLoc& loc) {
  if (!(o.max_pleat_amplitude_mm > 0) || !std::isfinite(o.max_pleat_amplitude_mm)) {
    Fail(loc, "max_pleat_amplitude_mm must be a positive number, got " +
                  Fmt(o.max_pleat_amplitude_mm));
  }
  if (o.segments_per_pleat < 2 || o.segments_per_pleat % 2 != 0) {
    Fail(loc, "segments_per_pleat must be even and at least 2, got " +
                  std::to_string(o.segments_per_pleat));
  }
  if (!(o.rib_half_thickness_mm >= 0) || !(o.rib_clearance_mm >= 0) ||
      !std::isfinite(o.rib_half_thickness_mm + o.rib_clearance_mm)) {
    Fail(loc, "rib_half_thickness_mm and rib_clearance_mm must not be negative, got " +
                  Fmt(o.rib_half_thickness_mm) + " and " + Fmt(o.rib_clearance_mm));
  }
}

void CheckRibs(const GoreSurfaceInput& in) {
  const int ribs = static_cast<int>(in.ribs.size());
  const int needed = in.closed_ring ? 3 : 2;
  if (ribs < needed) {
    Fail(in.loc, std::string(in.closed_ring ? "a closed ring" : "an open ring") + " needs at least " +
                     std::to_string(needed) + " ribs, got " + std::to_string(ribs));
  }
  const std::size_t rows = in.ribs[0].p_WE.size();
  for (int i = 0; i < ribs; ++i) {
    const RibEdge& rib = in.ribs[i];
    const std::string name = "rib " + std::to_string(i);
    if (rib.p_WE.size() < 2) {
      Fail(in.loc, name + " has " + std::to_string(rib.p_WE.size()) +
                       (rib.p_WE.size() == 1 ? " edge point" : " edge points") + "; it needs at least 2");
    }
    if (rib.p_WE.size() != rows) {
      Fail(in.loc, name + " has " + std::to_string(rib.p_WE.size()) + " edge points, rib 0 has " +
                       std::to_string(rows) + "; every rib needs the same number");
    }
    if (rib.p_WE_deployed.size() != rows) {
      Fail(in.loc, name + " has " + std::to_string(rib.p_WE_deployed.size()) +
                       " deployed edge points for " + std::to_string(rows) + " edge points");
    }
    for (std::size_t j = 0; j < rows; ++j) {
      if (!Finite(rib.p_WE[j]) || !Finite(rib.p_WE_deployed[j])) {
        Fail(in.loc, name + " point " + std::to_string(j) + " is not finite");
      }
      if (j > 0 && (rib.p_WE[j] - rib.p_WE[j - 1]).norm() < kTiny) {
        Fail(in.loc, name + " points " + std::to_string(j - 1) + " and " + std::to_string(j) +
                         " coincide");
      }
    }
  }
}

// The plane through the axis and the rib's deployed point farthest from it; the edge's tangents
// by central differences; the in-plane normals turned toward the focus side, which for an edge
// running outward and up (elevation from -45 to 135 degrees) is the side of axis - radial.
RibFrame MakeRibFrame(const RibEdge& rib, int index, const Eigen::Vector3d& p_WA,
                      const Eigen::Vector3d& axis_W, const SourceLoc& loc) {
  Eigen::Vector3d radial_W = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p_WE : rib.p_WE_deployed) {
    const Eigen::Vector3d v = p_WE - p_WA;
    const Eigen::Vector3d radial = v - v.dot(axis_W) * axis_W;
    if (radial.norm() > radial_W.norm()) radial_W = radial;
  }
  if (radial_W.norm() < kTiny) Fail(loc, "rib " + std::to_string(index) + " lies on the axis");
  RibFrame frame;
  frame.n_W = axis_W.cross(radial_W).normalized();
  const Eigen::Vector3d toward_focus_W = axis_W - radial_W.normalized();
  const std::size_t rows = rib.p_WE.size();
  for (std::size_t j = 0; j < rows; ++j) {
    const std::size_t lo = j == 0 ? 0 : j - 1;
    const std::size_t hi = j + 1 == rows ? j : j + 1;
    const Eigen::Vector3d t_W = (rib.p_WE[hi] - rib.p_WE[lo]).normalized();
    const Eigen::Vector3d t_in_plane_W = t_W - t_W.dot(frame.n_W) * frame.n_W;
    Eigen::Vector3d up_W = frame.n_W.cross(t_in_plane_W);
    up_W = up_W.norm() < kTiny ? toward_focus_W.normalized() : up_W.normalized();
    if (up_W.dot(toward_focus_W) < 0) up_W = -up_W;
    frame.t_W.push_back(t_W);
    frame.up_W.push_back(up_W);
  }
  return frame;
}

// the unit direction of p_b - p_a; for coincident points the tangential direction there
Eigen::Vector3d ChordDirection(const Eigen::Vector3d& p_a, const Eigen::Vector3d& p_b,
                               const Eigen::Vector3d& p_WA, const Eigen::Vector3d& axis_W,
                               const Eigen::Vector3d& fallback_W) {
  const Eigen::Vector3d chord = p_b - p_a;
  if (chord.norm() >= kTiny) return chord.normalized();
  const Eigen::Vector3d tangential = axis_W.cross(0.5 * (p_a + p_b) - p_WA);
  return tangential.norm() >= kTiny ? tangential.normalized() : fallback_W;
}

// the fold direction at fraction t across a row: from rib a's up normal to rib b's
Eigen::Vector3d FoldDirection(const Eigen::Vector3d& up_a, const Eigen::Vector3d& up_b, double t,
                              const Eigen::Vector3d& axis_W) {
  const Eigen::Vector3d v = (1.0 - t) * up_a + t * up_b;
  return v.norm() < kTiny ? axis_W : v.normalized();
}

// length of the lobe's polyline x_m c_hat + amplitude * shape_m (m = 0..S), and its derivative
// by the amplitude; shape_m = sign * sin(pi m / S) * fold direction
double LobeLength(const Eigen::Vector3d& step, const std::vector<Eigen::Vector3d>& shape,
                  double amplitude, double* derivative) {
  double length = 0, slope = 0;
  for (std::size_t m = 0; m + 1 < shape.size(); ++m) {
    const Eigen::Vector3d d_shape = shape[m + 1] - shape[m];
    const Eigen::Vector3d segment = step + amplitude * d_shape;
    const double s = segment.norm();
    length += s;
    if (s > 0) slope += segment.dot(d_shape) / s;
  }
  if (derivative) *derivative = slope;
  return length;
}

// The amplitude >= 0 for which the lobe is `material` long. The length is convex in the amplitude
// with zero slope at 0 (the shape ends at zero), so it rises monotonically; since the crest is a
// vertex the polyline is at least 2 * amplitude - width long, which brackets the root, and Newton
// from above the root converges monotonically.
double SolveLobeAmplitude(const Eigen::Vector3d& step, const std::vector<Eigen::Vector3d>& shape,
                          double width, double material) {
  if (material <= width) return 0.0;
  double amplitude = 0.5 * (material + width);
  for (int iteration = 0; iteration < 100; ++iteration) {
    double slope = 0;
    const double excess = LobeLength(step, shape, amplitude, &slope) - material;
    if (excess <= 1e-13 * material || slope <= 0) break;
    const double next = std::max(0.0, amplitude - excess / slope);
    if (next >= amplitude) break;
    amplitude = next;
  }
  return amplitude;
}

struct GoreContext {
  const RibEdge* a;
  const RibEdge* b;
  const RibFrame* frame_a;
  const RibFrame* frame_b;
  int pleats;
  int segments_per_pleat;
  double clearance_mm;
};

// One cross-section: columns = k * S + 1 points from p_a,j to p_b,j; returns the largest distance
// of a point from the chord.
double GatherRow(const GoreContext& g, std::size_t j, const Eigen::Vector3d& p_WA,
                 const Eigen::Vector3d& axis_W, std::vector<Eigen::Vector3d>* points) {
  const int k = g.pleats, S = g.segments_per_pleat;
  const Eigen::Vector3d& p_a = g.a->p_WE[j];
  const Eigen::Vector3d& p_b = g.b->p_WE[j];
  const double d = (p_b - p_a).norm();
  const double c = (g.b->p_WE_deployed[j] - g.a->p_WE_deployed[j]).norm();
  const Eigen::Vector3d c_hat = ChordDirection(p_a, p_b, p_WA, axis_W, g.frame_a->n_W);

  // chord widths and material lengths of the k lobes: the end lobes fold over the ribs' edges and
  // are wide enough that the next lobe, which folds toward the panels, starts outside their slabs
  std::vector<double> width(k, d / k), material(k, std::max(c, d) / k);
  if (k >= 3) {
    auto end_width = [&](const Eigen::Vector3d& n_W) {
      const double leave_slab = g.clearance_mm / std::max(std::abs(c_hat.dot(n_W)), 1e-3);
      return std::max(d / k, std::min(leave_slab, 0.25 * d));
    };
    width[0] = end_width(g.frame_a->n_W);
    width[k - 1] = end_width(g.frame_b->n_W);
    const double inner_width = (d - width[0] - width[k - 1]) / (k - 2);
    for (int L = 1; L + 1 < k; ++L) width[L] = inner_width;
    if (c > d) {
      material[0] = std::max(c / k, width[0]);
      material[k - 1] = std::max(c / k, width[k - 1]);
      const double inner_material = (c - material[0] - material[k - 1]) / (k - 2);
      for (int L = 1; L + 1 < k; ++L) material[L] = inner_material;
    } else {
      material = width;
    }
  }

  points->assign(static_cast<std::size_t>(k * S + 1), p_a);
  double x0 = 0, max_amplitude = 0;
  std::vector<Eigen::Vector3d> shape(S + 1);
  for (int L = 0; L < k; ++L) {
    const double sign = L % 2 == 0 ? 1.0 : -1.0;
    for (int m = 0; m <= S; ++m) {
      const double x = x0 + width[L] * m / S;
      const double t = d >= kTiny ? x / d : (L + static_cast<double>(m) / S) / k;
      const Eigen::Vector3d up =
          FoldDirection(g.frame_a->up_W[j], g.frame_b->up_W[j], std::clamp(t, 0.0, 1.0), axis_W);
      shape[m] = sign * std::sin(kPi * m / S) * up;
    }
    shape[0].setZero();
    shape[S].setZero();
    const Eigen::Vector3d step = (width[L] / S) * c_hat;
    const double amplitude = SolveLobeAmplitude(step, shape, width[L], material[L]);
    for (int m = 0; m <= S; ++m) {
      const Eigen::Vector3d offset = (x0 + width[L] * m / S) * c_hat + amplitude * shape[m];
      (*points)[static_cast<std::size_t>(L * S + m)] = p_a + offset;
      max_amplitude = std::max(max_amplitude, (offset - offset.dot(c_hat) * c_hat).norm());
    }
    x0 += width[L];
  }
  // the attachment points exactly, whatever the sums of widths rounded to
  points->front() = p_a;
  points->back() = p_b;
  return max_amplitude;
}

}  // namespace

int PleatCount(double max_rest_width_mm, double max_amplitude_mm) {
  const double ratio = max_rest_width_mm / (2.0 * max_amplitude_mm);
  int k = std::max(1, static_cast<int>(std::ceil(ratio - 1e-12)));
  if (k % 2 == 0) ++k;
  return k;
}

GoreSurface BuildGoreSurface(const GoreSurfaceInput& input, const GoreSurfaceOptions& options) {
  CheckOptions(options, input.loc);
  CheckRibs(input);
  if (!Finite(input.axis_W) || !Finite(input.p_WA) || input.axis_W.norm() < kTiny) {
    Fail(input.loc, "the axis needs a finite point and a non-zero direction");
  }
  const Eigen::Vector3d axis_W = input.axis_W.normalized();
  const int ribs = static_cast<int>(input.ribs.size());
  std::vector<RibFrame> frames;
  for (int i = 0; i < ribs; ++i) {
    frames.push_back(MakeRibFrame(input.ribs[i], i, input.p_WA, axis_W, input.loc));
  }

  GoreSurface out;
  out.mesh.name = options.mesh_name;
  const std::size_t rows = input.ribs[0].p_WE.size();
  const int gores = input.closed_ring ? ribs : ribs - 1;
  for (int gore = 0; gore < gores; ++gore) {
    const int ia = gore, ib = (gore + 1) % ribs;
    const RibEdge& a = input.ribs[ia];
    const RibEdge& b = input.ribs[ib];
    double max_rest_width = 0;
    for (std::size_t j = 0; j < rows; ++j) {
      max_rest_width = std::max(max_rest_width, (b.p_WE_deployed[j] - a.p_WE_deployed[j]).norm());
    }
    const GoreContext g{&a, &b, &frames[ia], &frames[ib],
                        PleatCount(max_rest_width, options.max_pleat_amplitude_mm),
                        options.segments_per_pleat,
                        options.rib_half_thickness_mm + options.rib_clearance_mm};

    // which winding faces the focus side: along-rib x chord against the ribs' up normals
    double facing = 0;
    for (std::size_t j = 0; j < rows; ++j) {
      const Eigen::Vector3d c_hat =
          ChordDirection(a.p_WE[j], b.p_WE[j], input.p_WA, axis_W, frames[ia].n_W);
      facing += (frames[ia].t_W[j] + frames[ib].t_W[j])
                    .cross(c_hat)
                    .dot(frames[ia].up_W[j] + frames[ib].up_W[j]);
    }
    const bool flip = facing < 0;

    GoreInfo info;
    info.rib_a = ia;
    info.rib_b = ib;
    info.pleats = g.pleats;
    info.columns = g.pleats * g.segments_per_pleat + 1;
    info.rows = static_cast<int>(rows);
    info.first_vertex = static_cast<std::uint32_t>(out.mesh.positions_mm.size());
    const std::size_t columns = static_cast<std::size_t>(info.columns);
    std::vector<Eigen::Vector3d> p_WV;
    p_WV.reserve(rows * columns);
    std::vector<Eigen::Vector3d> row;
    for (std::size_t j = 0; j < rows; ++j) {
      info.max_amplitude_mm =
          std::max(info.max_amplitude_mm, GatherRow(g, j, input.p_WA, axis_W, &row));
      p_WV.insert(p_WV.end(), row.begin(), row.end());
    }

    // two triangles a quad; area-weighted face normals summed at the vertices
    std::vector<Eigen::Vector3d> normal_sum(p_WV.size(), Eigen::Vector3d::Zero());
    auto add_triangle = [&](std::size_t v0, std::size_t v1, std::size_t v2) {
      if (flip) std::swap(v1, v2);
      const Eigen::Vector3d n = (p_WV[v1] - p_WV[v0]).cross(p_WV[v2] - p_WV[v0]);
      for (std::size_t v : {v0, v1, v2}) {
        normal_sum[v] += n;
        out.mesh.indices.push_back(info.first_vertex + static_cast<std::uint32_t>(v));
      }
    };
    for (std::size_t j = 0; j + 1 < rows; ++j) {
      for (std::size_t m = 0; m + 1 < columns; ++m) {
        const std::size_t v00 = j * columns + m, v01 = v00 + 1;
        const std::size_t v10 = v00 + columns, v11 = v10 + 1;
        add_triangle(v00, v10, v01);
        add_triangle(v01, v10, v11);
      }
    }
    for (std::size_t v = 0; v < p_WV.size(); ++v) {
      const std::size_t j = v / columns;
      Eigen::Vector3d n = normal_sum[v];
      if (n.norm() < kTiny * kTiny) {
        // every triangle at this vertex is degenerate: the ribs' up normals stand in
        n = frames[ia].up_W[j] + frames[ib].up_W[j];
        if (n.norm() < kTiny) n = axis_W;
      }
      out.mesh.positions_mm.push_back(p_WV[v].cast<float>());
      out.mesh.normals.push_back(n.normalized().cast<float>());
    }
    out.gores.push_back(info);
  }
  return out;
}

}  // namespace unfurl
