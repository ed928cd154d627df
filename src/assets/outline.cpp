// Plane outlines for extruded parts and their triangulation: holes are bridged into the outer
// ring (Eberly, "Triangulation by Ear Clipping"), then ears are clipped one at a time.
#include "assets/outline.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// inclusive of the triangle's edges; the triangle is counter-clockwise
bool InTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c, double eps) {
  return Cross(a, b, p) >= -eps && Cross(b, c, p) >= -eps && Cross(c, a, p) >= -eps;
}

// splices `hole` (indices into pts) into `poly` through a bridge visible from both
void BridgeHole(const std::vector<Eigen::Vector2d>& pts, const std::vector<std::uint32_t>& hole,
                double eps, std::vector<std::uint32_t>* poly) {
  // the hole's rightmost vertex M
  std::size_t m_pos = 0;
  for (std::size_t k = 1; k < hole.size(); ++k) {
    if (pts[hole[k]].x() > pts[hole[m_pos]].x()) m_pos = k;
  }
  const Eigen::Vector2d m = pts[hole[m_pos]];

  // the nearest edge of the polygon hit by the ray from M toward +x
  const std::size_t n = poly->size();
  double best_x = std::numeric_limits<double>::infinity();
  std::size_t p_pos = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = pts[(*poly)[k]];
    const Eigen::Vector2d& b = pts[(*poly)[(k + 1) % n]];
    if ((a.y() > m.y()) == (b.y() > m.y())) continue;
    const double x = a.x() + (m.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    if (x >= m.x() && x < best_x) {
      best_x = x;
      p_pos = a.x() > b.x() ? k : (k + 1) % n;
    }
  }
  const Eigen::Vector2d hit(best_x, m.y());

  // a vertex inside triangle (M, hit, P) would block the bridge: take the one nearest in angle
  Eigen::Vector2d p = pts[(*poly)[p_pos]];
  Eigen::Vector2d t0 = m, t1 = hit, t2 = p;
  if (Cross(t0, t1, t2) < 0) std::swap(t1, t2);
  double best_cos = -2;
  double best_dist = std::numeric_limits<double>::infinity();
  bool blocked = false;
  std::size_t blocked_pos = p_pos;
  for (std::size_t k = 0; k < n; ++k) {
    if (k == p_pos) continue;
    const Eigen::Vector2d& r = pts[(*poly)[k]];
    if (r == p || r.x() < m.x() || !InTriangle(r, t0, t1, t2, eps)) continue;
    const Eigen::Vector2d d = r - m;
    const double dist = d.norm();
    if (dist == 0) continue;
    const double cos_angle = d.x() / dist;
    if (cos_angle > best_cos + 1e-12 || (std::abs(cos_angle - best_cos) <= 1e-12 && dist < best_dist)) {
      best_cos = cos_angle;
      best_dist = dist;
      blocked_pos = k;
      blocked = true;
    }
  }
  if (blocked) p_pos = blocked_pos;

  // poly[..P], M, the hole round to M again, P, poly[P+1..]
  std::vector<std::uint32_t> spliced;
  spliced.reserve(n + hole.size() + 2);
  spliced.insert(spliced.end(), poly->begin(), poly->begin() + static_cast<std::ptrdiff_t>(p_pos) + 1);
  for (std::size_t k = 0; k <= hole.size(); ++k) spliced.push_back(hole[(m_pos + k) % hole.size()]);
  spliced.push_back((*poly)[p_pos]);
  spliced.insert(spliced.end(), poly->begin() + static_cast<std::ptrdiff_t>(p_pos) + 1, poly->end());
  *poly = std::move(spliced);
}

}  // namespace

double SignedArea2(const Ring& ring) {
  double sum = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[(i + 1) % ring.size()];
    sum += a.x() * b.y() - b.x() * a.y();
  }
  return sum;
}

Ring Reversed(const Ring& ring) { return Ring(ring.rbegin(), ring.rend()); }

Ring CircleRing(const Eigen::Vector2d& center_mm, double radius_mm, int segments) {
  Ring ring;
  ring.reserve(static_cast<std::size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    ring.push_back(center_mm + radius_mm * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return ring;
}

Ring RectangleRing(const Eigen::Vector2d& min_mm, const Eigen::Vector2d& max_mm) {
  return {min_mm, {max_mm.x(), min_mm.y()}, max_mm, {min_mm.x(), max_mm.y()}};
}

void AppendArc(const Eigen::Vector2d& center_mm, double radius_mm, double a0_rad, double a1_rad,
               int segments_per_turn, Ring* ring) {
  const int steps = std::max(
      1, static_cast<int>(std::ceil(std::abs(a1_rad - a0_rad) / (2 * kPi / segments_per_turn) - 1e-9)));
  for (int i = 0; i <= steps; ++i) {
    const double a = a0_rad + (a1_rad - a0_rad) * i / steps;
    const Eigen::Vector2d p = center_mm + radius_mm * Eigen::Vector2d(std::cos(a), std::sin(a));
    if (!ring->empty() && (ring->back() - p).norm() < 1e-9) continue;
    ring->push_back(p);
  }
}

Ring ConvexHull(std::vector<Eigen::Vector2d> points) {
  // Andrew's monotone chain
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  Ring hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-9) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-9) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

Ring LinkRing(double length_mm, double half_width_mm, double r0_mm, double r1_mm,
              int segments_per_turn) {
  const double b0 = std::asin(half_width_mm / r0_mm);
  const double b1 = std::asin(half_width_mm / r1_mm);
  Ring ring;
  // the far boss, then back along the upper edge and round the origin's boss
  AppendArc({length_mm, 0}, r1_mm, -kPi + b1, kPi - b1, segments_per_turn, &ring);
  AppendArc({0, 0}, r0_mm, b0, 2 * kPi - b0, segments_per_turn, &ring);
  return ring;
}

Ring TwoArmRing(double a_rad, double a_length_mm, double b_rad, double b_length_mm,
                double half_width_mm, double r0_mm, double r_tip_mm, int segments_per_turn) {
  const double w = half_width_mm;
  const double b0 = std::asin(w / r0_mm);
  const double b1 = std::asin(w / r_tip_mm);
  const Eigen::Vector2d d_a(std::cos(a_rad), std::sin(a_rad));
  const Eigen::Vector2d d_b(std::cos(b_rad), std::sin(b_rad));
  const Eigen::Vector2d n_a(-d_a.y(), d_a.x());
  const Eigen::Vector2d n_b(-d_b.y(), d_b.x());
  Ring ring;
  // arm B's tip
  AppendArc(b_length_mm * d_b, r_tip_mm, b_rad - kPi + b1, b_rad + kPi - b1, segments_per_turn,
            &ring);
  // the crotch between the arms: the corner where B's upper edge meets A's lower edge, or the
  // boss's arc where that corner would lie inside the boss
  Eigen::Matrix2d lines;
  lines.row(0) = n_b.transpose();
  lines.row(1) = n_a.transpose();
  const Eigen::Vector2d corner = lines.inverse() * Eigen::Vector2d(w, -w);
  if (corner.norm() >= r0_mm) {
    ring.push_back(corner);
  } else {
    AppendArc({0, 0}, r0_mm, b_rad + b0, a_rad - b0, segments_per_turn, &ring);
  }
  // arm A's tip, then round the origin's boss on the outside back to arm B
  AppendArc(a_length_mm * d_a, r_tip_mm, a_rad - kPi + b1, a_rad + kPi - b1, segments_per_turn,
            &ring);
  AppendArc({0, 0}, r0_mm, a_rad + b0, b_rad + 2 * kPi - b0, segments_per_turn, &ring);
  return ring;
}

std::vector<std::array<std::uint32_t, 3>> TriangulateOutline(const Outline& outline) {
  // every point, outer ring first, and a tolerance scaled to the outline's size
  std::vector<Eigen::Vector2d> pts(outline.outer);
  std::vector<std::vector<std::uint32_t>> holes;
  for (const Ring& hole : outline.holes) {
    std::vector<std::uint32_t> idx;
    for (const Eigen::Vector2d& p : hole) {
      idx.push_back(static_cast<std::uint32_t>(pts.size()));
      pts.push_back(p);
    }
    holes.push_back(std::move(idx));
  }
  double extent = 0;
  for (const Eigen::Vector2d& p : pts) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(1.0, extent * extent);

  std::vector<std::uint32_t> poly(outline.outer.size());
  std::iota(poly.begin(), poly.end(), 0u);

  // bridge holes in order of their rightmost x, rightmost first
  std::vector<std::size_t> order(holes.size());
  std::iota(order.begin(), order.end(), 0);
  auto max_x = [&](std::size_t h) {
    double x = -std::numeric_limits<double>::infinity();
    for (std::uint32_t i : holes[h]) x = std::max(x, pts[i].x());
    return x;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return max_x(a) > max_x(b); });
  for (std::size_t h : order) BridgeHole(pts, holes[h], eps, &poly);

  // clip ears from a doubly linked ring
  const std::size_t n = poly.size();
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(n);
  std::size_t remaining = n;
  std::size_t i = 0;
  std::size_t misses = 0;
  auto is_ear = [&](std::size_t v) {
    const Eigen::Vector2d& a = pts[poly[prev[v]]];
    const Eigen::Vector2d& b = pts[poly[v]];
    const Eigen::Vector2d& c = pts[poly[next[v]]];
    if (Cross(a, b, c) <= eps) return false;
    for (std::size_t u = next[next[v]]; u != prev[v]; u = next[u]) {
      const Eigen::Vector2d& p = pts[poly[u]];
      if (p == a || p == b || p == c) continue;
      if (InTriangle(p, a, b, c, eps)) return false;
    }
    return true;
  };
  while (remaining > 3) {
    // a ring with no ear left is degenerate; clip anyway so that the loop ends
    if (is_ear(i) || misses > remaining) {
      triangles.push_back({poly[prev[i]], poly[i], poly[next[i]]});
      next[prev[i]] = next[i];
      prev[next[i]] = prev[i];
      --remaining;
      i = prev[i];
      misses = 0;
    } else {
      i = next[i];
      ++misses;
    }
  }
  triangles.push_back({poly[prev[i]], poly[i], poly[next[i]]});
  return triangles;
}

}  // namespace unfurl
