#include "ssq/render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ssq::render {

Camera Camera::fit(const Points& points, const ViewDirection& view, int width, int height, double margin) {
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  double az = view.azimuth * kDegree, el = view.elevation * kDegree;
  Camera c;
  c.toward_viewer_ = Eigen::Vector3d(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  // World y is up on screen unless we look along it; then −z (top view) or +z (bottom view) is.
  Eigen::Vector3d world_up(0, 1, 0);
  if (std::abs(c.toward_viewer_.y()) > 0.999999) world_up = Eigen::Vector3d(0, 0, c.toward_viewer_.y() > 0 ? -1 : 1);
  c.right_ = world_up.cross(c.toward_viewer_).normalized();
  c.up_ = c.toward_viewer_.cross(c.right_);

  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x, lo_z = lo_x,
         hi_z = -lo_x;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    Eigen::Vector3d p = points.row(i).transpose();
    lo_x = std::min(lo_x, p.dot(c.right_));
    hi_x = std::max(hi_x, p.dot(c.right_));
    lo_y = std::min(lo_y, p.dot(c.up_));
    hi_y = std::max(hi_y, p.dot(c.up_));
    lo_z = std::min(lo_z, p.dot(c.toward_viewer_));
    hi_z = std::max(hi_z, p.dot(c.toward_viewer_));
  }
  if (points.rows() == 0) lo_x = hi_x = lo_y = hi_y = lo_z = hi_z = 0;
  c.center_ = (lo_x + hi_x) / 2 * c.right_ + (lo_y + hi_y) / 2 * c.up_ + (lo_z + hi_z) / 2 * c.toward_viewer_;
  double half_x = (hi_x - lo_x) / 2, half_y = (hi_y - lo_y) / 2;
  double pad = margin * std::min(width, height);
  double avail_x = std::max(1.0, width / 2.0 - pad), avail_y = std::max(1.0, height / 2.0 - pad);
  double sx = half_x > 0 ? avail_x / half_x : std::numeric_limits<double>::infinity();
  double sy = half_y > 0 ? avail_y / half_y : std::numeric_limits<double>::infinity();
  c.scale_ = std::min(sx, sy);
  if (!std::isfinite(c.scale_)) c.scale_ = 1;  // a single point
  c.screen_x_ = width / 2.0;
  c.screen_y_ = height / 2.0;
  return c;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& p) const {
  Eigen::Vector3d d = p - center_;
  return {screen_x_ + scale_ * d.dot(right_), screen_y_ - scale_ * d.dot(up_), -d.dot(toward_viewer_)};
}

Camera Camera::scaled(double factor) const {
  Camera c = *this;
  c.scale_ *= factor;
  c.screen_x_ *= factor;
  c.screen_y_ *= factor;
  return c;
}

}  // namespace ssq::render
