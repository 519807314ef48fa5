#include "ssq/param/transition.h"

#include <cmath>

namespace ssq::param {

Eigen::Vector2d rotate(const Eigen::Vector2d& x, int k) {
  switch (((k % 4) + 4) % 4) {
    case 1: return {-x.y(), x.x()};
    case 2: return {-x.x(), -x.y()};
    case 3: return {x.y(), -x.x()};
    default: return x;
  }
}

Eigen::Vector2d Transition::apply(const Eigen::Vector2d& x) const { return rotate(x, rotation) + translation; }

Transition Transition::inverse() const {
  Transition inv;
  inv.rotation = (4 - rotation) % 4;
  inv.translation = -rotate(translation, inv.rotation);
  return inv;
}

bool Transition::is_identity() const { return rotation == 0 && translation.norm() < 1e-9; }

bool Transition::same_as(const Transition& other) const {
  return rotation == other.rotation && (translation - other.translation).norm() < 1e-6;
}

Transition operator*(const Transition& a, const Transition& b) {
  Transition c;
  c.rotation = (a.rotation + b.rotation) % 4;
  c.translation = rotate(b.translation, a.rotation) + a.translation;
  return c;
}

Eigen::Vector2d square_corner(int k) {
  static const double s[4] = {0, 1, 1, 0}, t[4] = {0, 0, 1, 1};
  k = ((k % 4) + 4) % 4;
  return {s[k], t[k]};
}

Transition side_transition(int alpha_side, int beta_side) {
  // Side k runs along R^k·(1,0); β's side traversed backwards runs along
  // R^(beta_side+2)·(1,0), which must become α's side direction.
  Transition T;
  T.rotation = (((alpha_side - beta_side - 2) % 4) + 4) % 4;
  T.translation = square_corner(alpha_side) - rotate(square_corner(beta_side + 1), T.rotation);
  return T;
}

bool in_unit_square(const Eigen::Vector2d& x, double tolerance) {
  return x.x() >= -tolerance && x.x() <= 1 + tolerance && x.y() >= -tolerance && x.y() <= 1 + tolerance;
}

}  // namespace ssq::param
