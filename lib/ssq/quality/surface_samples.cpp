#include "ssq/quality/surface_samples.h"

#include <cmath>

namespace ssq::quality {
namespace {

double triangle_area(const mesh::Vertices& V, const Triangle& t) {
  const Eigen::Vector3d a = V.row(t[0]).transpose(), b = V.row(t[1]).transpose(), c = V.row(t[2]).transpose();
  return 0.5 * (b - a).cross(c - a).norm();
}

}  // namespace

double total_area(const mesh::Vertices& positions, const std::vector<Triangle>& triangles) {
  double area = 0;
  for (const Triangle& t : triangles) area += triangle_area(positions, t);
  return area;
}

std::vector<FaceSample> sample_triangles(const mesh::Vertices& positions, const std::vector<Triangle>& triangles,
                                         long count) {
  std::vector<FaceSample> samples;
  const double area = total_area(positions, triangles);
  if (count <= 0 || !(area > 0)) return samples;
  samples.reserve(static_cast<std::size_t>(count));
  constexpr double kAlpha1 = 0.7548776662466927, kAlpha2 = 0.5698402909980532;
  double cumulative = 0;
  long assigned = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    cumulative += triangle_area(positions, triangles[t]);
    const long until = t + 1 == triangles.size() ? count : std::lround(count * (cumulative / area));
    const long here = until - assigned;
    if (here <= 0) continue;
    assigned = until;
    const Eigen::Vector3d a = positions.row(triangles[t][0]).transpose();
    const Eigen::Vector3d ab = positions.row(triangles[t][1]).transpose() - a;
    const Eigen::Vector3d ac = positions.row(triangles[t][2]).transpose() - a;
    for (long k = 0; k < here; ++k) {
      double u = 1.0 / 3.0 + k * kAlpha1, v = 1.0 / 3.0 + k * kAlpha2;
      u -= std::floor(u);
      v -= std::floor(v);
      if (u + v > 1) {
        u = 1 - u;
        v = 1 - v;
      }
      samples.push_back({a + u * ab + v * ac, static_cast<int>(t)});
    }
  }
  return samples;
}

}  // namespace ssq::quality
