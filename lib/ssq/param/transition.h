#pragma once
// Transition functions between patch charts (§5.1, Eq. 5): a rotation by a
// multiple of π/2 followed by a translation. Because every chart is the unit
// square with its corners at integer points, every translation that arises
// from gluing squares side to side is an integer vector.
#include <Eigen/Core>

namespace ssq::param {

// x ↦ R^rotation · x + translation, R the rotation by +π/2 (counter-clockwise).
struct Transition {
  int rotation = 0;  // in [0, 4)
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();

  Eigen::Vector2d apply(const Eigen::Vector2d& x) const;
  Transition inverse() const;
  bool is_identity() const;
  // Same rotation and (integer) translation.
  bool same_as(const Transition& other) const;
  // (a * b)(x) = a(b(x)).
  friend Transition operator*(const Transition& a, const Transition& b);
};

// R^k · x.
Eigen::Vector2d rotate(const Eigen::Vector2d& x, int k);

// Corner k of the unit square, counter-clockwise from the origin: (0,0), (1,0), (1,1), (0,1).
Eigen::Vector2d square_corner(int k);

// The transition from the chart of patch β to the chart of patch α when side
// `beta_side` of β is glued to side `alpha_side` of α with opposite
// orientation (both patches counter-clockwise): β's corner beta_side+1 lands
// on α's corner alpha_side and β's square lies outside α's across that side.
Transition side_transition(int alpha_side, int beta_side);

// True when x lies in the unit square enlarged by `tolerance` on every side.
bool in_unit_square(const Eigen::Vector2d& x, double tolerance = 0);

}  // namespace ssq::param
