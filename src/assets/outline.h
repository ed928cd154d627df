// Plane outlines (a closed ring with holes) that parametric parts are extruded from, the few
// shapes the thesis's parts need, and an ear-clipping triangulation of an outline's face.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace unfurl {

using Ring = std::vector<Eigen::Vector2d>;

// A region of the plane, millimetres: outer ring counter-clockwise, holes clockwise, no ring
// touching another, no two consecutive points equal, no three consecutive points collinear.
struct Outline {
  Ring outer;
  std::vector<Ring> holes;
};

// Twice the signed area of a ring: positive when counter-clockwise.
double SignedArea2(const Ring& ring);

// The ring traversed the other way.
Ring Reversed(const Ring& ring);

// A circle as a counter-clockwise ring of `segments` points, the first at angle 0.
Ring CircleRing(const Eigen::Vector2d& center_mm, double radius_mm, int segments);

// An axis-aligned rectangle, counter-clockwise from its lower-left corner.
Ring RectangleRing(const Eigen::Vector2d& min_mm, const Eigen::Vector2d& max_mm);

// Appends points of the arc of `radius_mm` about `center_mm` from angle a0 to a1 (radians,
// counter-clockwise when a1 > a0), both ends included, with steps of at most 2*pi/segments_per_turn.
void AppendArc(const Eigen::Vector2d& center_mm, double radius_mm, double a0_rad, double a1_rad,
               int segments_per_turn, Ring* ring);

// The convex hull of `points`, counter-clockwise, without collinear points.
Ring ConvexHull(std::vector<Eigen::Vector2d> points);

// A flat bar from the origin to (length, 0): half-width `half_width_mm`, a boss of radius r0 at
// the origin and r1 at the far end (both larger than the half-width), rounded all round.
Ring LinkRing(double length_mm, double half_width_mm, double r0_mm, double r1_mm,
              int segments_per_turn);

// Two bars from a common boss at the origin: arm A to a_length*(cos a, sin a), arm B to
// b_length*(cos b, sin b), with b clockwise of a by less than 180 degrees. Bosses as LinkRing.
Ring TwoArmRing(double a_rad, double a_length_mm, double b_rad, double b_length_mm,
                double half_width_mm, double r0_mm, double r_tip_mm, int segments_per_turn);

// Triangulates the face of an outline. Indices count through outer then each hole in order;
// triangles are counter-clockwise. Deterministic.
std::vector<std::array<std::uint32_t, 3>> TriangulateOutline(const Outline& outline);

}  // namespace unfurl
