#include "ssq/render/raster.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace ssq::render {
namespace {

// Twice the signed area of (a, b, p), positive when p is left of a→b in a
// y-up frame (we flip the sign convention consistently, so only signs matter).
inline double edge(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// Top-left rule for an edge a→b of a triangle with positive `edge` orientation
// in screen coordinates (y down): the edge owns samples exactly on it when it
// is a "top" edge (horizontal, going right… in this orientation) or a "left" edge.
inline bool owns_boundary(double ax, double ay, double bx, double by) {
  double dx = bx - ax, dy = by - ay;
  return (dy < 0) || (dy == 0 && dx > 0);
}

inline double segment_distance(double px, double py, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               double& t) {
  double dx = b.x() - a.x(), dy = b.y() - a.y();
  double len2 = dx * dx + dy * dy;
  t = len2 > 0 ? ((px - a.x()) * dx + (py - a.y()) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  double qx = a.x() + t * dx - px, qy = a.y() + t * dy - py;
  return std::sqrt(qx * qx + qy * qy);
}

inline bool visible(const DepthBuffer* depth, int x, int y, double z, double offset) {
  if (!depth || depth->triangle(x, y) < 0) return true;
  return z <= depth->depth(x, y) + offset;
}

// Coverage of the segments of a polyline at every sample they touch, combined
// by maximum so that joints are not darker than the rest.
template <typename Visit>
void polyline_coverage(const Image& image, const Eigen::Vector3d* points, std::size_t count, double width,
                       Visit&& visit) {
  double half = width / 2;
  for (std::size_t i = 0; i + 1 < count || (count == 1 && i == 0); ++i) {
    const Eigen::Vector3d& a = points[i];
    const Eigen::Vector3d& b = count == 1 ? points[i] : points[i + 1];
    int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - half - 1)));
    int x1 = std::min(image.width() - 1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + half + 1)));
    int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - half - 1)));
    int y1 = std::min(image.height() - 1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + half + 1)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        double t;
        double d = segment_distance(x + 0.5, y + 0.5, a, b, t);
        double coverage = std::clamp(half + 0.5 - d, 0.0, 1.0);
        if (coverage <= 0) continue;
        visit(x, y, coverage, a.z() + t * (b.z() - a.z()));
      }
  }
}

}  // namespace

DepthBuffer::DepthBuffer(int width, int height)
    : width_(width),
      height_(height),
      depth_(static_cast<std::size_t>(width) * height, std::numeric_limits<float>::infinity()),
      triangle_(static_cast<std::size_t>(width) * height, -1) {}

void rasterize_triangles(const ScreenPoints& points, const std::vector<std::array<int, 3>>& triangles,
                         DepthBuffer& buffer, const std::vector<int>* subset) {
  const int W = buffer.width(), H = buffer.height();
  const int count = static_cast<int>(subset ? subset->size() : triangles.size());
  for (int i = 0; i < count; ++i) {
    const int t = subset ? (*subset)[i] : i;
    const Eigen::Vector3d* p[3] = {&points[triangles[t][0]], &points[triangles[t][1]], &points[triangles[t][2]]};
    double area = edge(p[0]->x(), p[0]->y(), p[1]->x(), p[1]->y(), p[2]->x(), p[2]->y());
    if (!(std::abs(area) > 0)) continue;  // edge-on or degenerate: covers no sample centre robustly
    if (area < 0) {
      std::swap(p[1], p[2]);
      area = -area;
    }
    double min_x = std::min({p[0]->x(), p[1]->x(), p[2]->x()}), max_x = std::max({p[0]->x(), p[1]->x(), p[2]->x()});
    double min_y = std::min({p[0]->y(), p[1]->y(), p[2]->y()}), max_y = std::max({p[0]->y(), p[1]->y(), p[2]->y()});
    int x0 = std::max(0, static_cast<int>(std::ceil(min_x - 0.5)));
    int x1 = std::min(W - 1, static_cast<int>(std::floor(max_x - 0.5)));
    int y0 = std::max(0, static_cast<int>(std::ceil(min_y - 0.5)));
    int y1 = std::min(H - 1, static_cast<int>(std::floor(max_y - 0.5)));
    if (x0 > x1 || y0 > y1) continue;
    bool own[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = *p[(k + 1) % 3];
      const Eigen::Vector3d& b = *p[(k + 2) % 3];
      own[k] = owns_boundary(a.x(), a.y(), b.x(), b.y());
    }
    double inv_area = 1.0 / area;
    for (int y = y0; y <= y1; ++y) {
      double py = y + 0.5;
      for (int x = x0; x <= x1; ++x) {
        double px = x + 0.5;
        double w[3];
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) {
          const Eigen::Vector3d& a = *p[(k + 1) % 3];
          const Eigen::Vector3d& b = *p[(k + 2) % 3];
          w[k] = edge(a.x(), a.y(), b.x(), b.y(), px, py);
          inside = w[k] > 0 || (w[k] == 0 && own[k]);
        }
        if (!inside) continue;
        double z = (w[0] * p[0]->z() + w[1] * p[1]->z() + w[2] * p[2]->z()) * inv_area;
        if (z < buffer.depth(x, y)) buffer.write(x, y, static_cast<float>(z), t);
      }
    }
  }
}

Eigen::Vector3d barycentric(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, int x,
                            int y) {
  double px = x + 0.5, py = y + 0.5;
  double area = edge(a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
  if (area == 0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  double w0 = edge(b.x(), b.y(), c.x(), c.y(), px, py) / area;
  double w1 = edge(c.x(), c.y(), a.x(), a.y(), px, py) / area;
  return {w0, w1, 1 - w0 - w1};
}

void draw_segment(Image& image, const DepthBuffer* depth, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const LineStyle& style) {
  // One segment has no joints to merge.
  const Eigen::Vector3d ends[2] = {a, b};
  polyline_coverage(image, ends, 2, style.width, [&](int x, int y, double coverage, double z) {
    if (visible(depth, x, y, z, style.depth_offset)) image.blend(x, y, style.color, static_cast<float>(coverage));
  });
}

void draw_polyline(Image& image, const DepthBuffer* depth, const ScreenPoints& points, const LineStyle& style) {
  if (points.size() <= 2) {
    if (!points.empty()) draw_segment(image, depth, points.front(), points.back(), style);
    return;
  }
  std::unordered_map<long long, float> coverage_at;
  std::vector<long long> order;  // first-touch order keeps the result deterministic
  polyline_coverage(image, points.data(), points.size(), style.width, [&](int x, int y, double coverage, double z) {
    if (!visible(depth, x, y, z, style.depth_offset)) return;
    long long key = static_cast<long long>(y) * image.width() + x;
    auto [it, inserted] = coverage_at.emplace(key, static_cast<float>(coverage));
    if (inserted)
      order.push_back(key);
    else
      it->second = std::max(it->second, static_cast<float>(coverage));
  });
  for (long long key : order)
    image.blend(static_cast<int>(key % image.width()), static_cast<int>(key / image.width()), style.color,
                coverage_at[key]);
}

void draw_disc(Image& image, const DepthBuffer* depth, const Eigen::Vector3d& center, double radius,
               const Color& fill, const Color& outline, double outline_width, double depth_offset) {
  int cx = static_cast<int>(std::floor(center.x())), cy = static_cast<int>(std::floor(center.y()));
  if (cx >= 0 && cy >= 0 && cx < image.width() && cy < image.height() &&
      !visible(depth, cx, cy, center.z(), depth_offset))
    return;
  int x0 = std::max(0, static_cast<int>(std::floor(center.x() - radius - 1)));
  int x1 = std::min(image.width() - 1, static_cast<int>(std::ceil(center.x() + radius + 1)));
  int y0 = std::max(0, static_cast<int>(std::floor(center.y() - radius - 1)));
  int y1 = std::min(image.height() - 1, static_cast<int>(std::ceil(center.y() + radius + 1)));
  double inner = radius - outline_width;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      double dx = x + 0.5 - center.x(), dy = y + 0.5 - center.y();
      double d = std::sqrt(dx * dx + dy * dy);
      double disc = std::clamp(radius + 0.5 - d, 0.0, 1.0);
      if (disc <= 0) continue;
      double core = std::clamp(inner + 0.5 - d, 0.0, 1.0);
      image.blend(x, y, mix(outline, fill, static_cast<float>(core)), static_cast<float>(disc));
    }
}

}  // namespace ssq::render
