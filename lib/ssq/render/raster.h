#pragma once
// The rasterizer: a z-buffer of triangle ids (shading happens afterwards, once
// per visible sample), and anti-aliased thick lines and discs composited over
// an image with a depth test against that buffer.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "ssq/render/image.h"

namespace ssq::render {

// Nearest depth and triangle id per sample; id −1 where nothing was drawn.
class DepthBuffer {
 public:
  DepthBuffer(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  float depth(int x, int y) const { return depth_[index(x, y)]; }
  int triangle(int x, int y) const { return triangle_[index(x, y)]; }
  void write(int x, int y, float depth, int triangle) {
    depth_[index(x, y)] = depth;
    triangle_[index(x, y)] = triangle;
  }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  int width_, height_;
  std::vector<float> depth_;
  std::vector<int> triangle_;
};

// Screen-space points: x, y in samples, z depth (smaller is nearer).
using ScreenPoints = std::vector<Eigen::Vector3d>;

// Draws every triangle whose sample centres (x + ½, y + ½) it covers, with a
// top-left fill rule so that a shared edge is drawn exactly once. Depth is
// interpolated linearly (orthographic). Ties keep the earlier triangle.
// With `subset`, only those triangles (ids into `triangles`) are drawn.
void rasterize_triangles(const ScreenPoints& points, const std::vector<std::array<int, 3>>& triangles,
                         DepthBuffer& buffer, const std::vector<int>* subset = nullptr);

// Barycentric coordinates of the sample centre (x, y) in triangle (a, b, c).
Eigen::Vector3d barycentric(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, int x,
                            int y);

struct LineStyle {
  Color color{0, 0, 0, 1};
  double width = 2;  // in samples
  // A sample of the line is hidden when its depth exceeds the surface depth
  // there by more than this (world units); no depth test without a buffer.
  double depth_offset = 0;
};

// An anti-aliased segment with round caps: coverage falls from 1 to 0 over one
// sample at distance width/2 from the segment.
void draw_segment(Image& image, const DepthBuffer* depth, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const LineStyle& style);

// A connected polyline drawn so that overlapping joints are not composited twice.
void draw_polyline(Image& image, const DepthBuffer* depth, const ScreenPoints& points, const LineStyle& style);

// A filled anti-aliased disc with an outline ring, visible when its centre is
// (within depth_offset of) the surface there or in front of it.
void draw_disc(Image& image, const DepthBuffer* depth, const Eigen::Vector3d& center, double radius,
               const Color& fill, const Color& outline, double outline_width, double depth_offset);

}  // namespace ssq::render
