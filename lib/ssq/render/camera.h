#pragma once
// An orthographic camera fitted to the screen-space bounding box of a shape.
// Screen coordinates are continuous: pixel (i, j) covers [i, i+1) × [j, j+1),
// x to the right, y down; depth grows away from the viewer, in world units.
#include <Eigen/Core>

namespace ssq::render {

// Where the viewer sits, in degrees: azimuth about the world y axis (0 looks
// down −z, i.e. the viewer is on +z; 90 puts the viewer on +x), elevation
// above the xz plane (90 looks straight down).
struct ViewDirection {
  double azimuth = 30;
  double elevation = 20;
};

class Camera {
 public:
  using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

  // The view from `view`, scaled and centred so that the bounding rectangle of
  // the projected points fills a width × height viewport but for `margin` (a
  // fraction of the smaller side) on every side.
  // \pre width, height > 0; at least one point.
  static Camera fit(const Points& points, const ViewDirection& view, int width, int height, double margin = 0.04);

  // (x, y) in pixels and depth.
  Eigen::Vector3d project(const Eigen::Vector3d& p) const;
  // Unit vector from the scene towards the viewer.
  const Eigen::Vector3d& toward_viewer() const { return toward_viewer_; }
  const Eigen::Vector3d& right() const { return right_; }
  const Eigen::Vector3d& up() const { return up_; }
  double pixels_per_unit() const { return scale_; }
  // The same view on a viewport `factor` times larger in each direction
  // (supersampling): pixel coordinates are multiplied by `factor`.
  Camera scaled(double factor) const;

 private:
  Eigen::Vector3d center_, right_, up_, toward_viewer_;
  double scale_ = 1, screen_x_ = 0, screen_y_ = 0;
};

}  // namespace ssq::render
