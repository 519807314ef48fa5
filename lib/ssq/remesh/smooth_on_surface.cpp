#include "ssq/remesh/smooth_on_surface.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "ssq/quality/surface_projector.h"

namespace ssq::remesh {
namespace {

// A move may lower the worst corner of the quads around a vertex to this
// scaled Jacobian (corner angles between 30° and 150°), not further.
constexpr double kAcceptableJacobian = 0.5;
// Vertices this many edges from a quad with an inverted corner are moved.
constexpr int kRadius = 2;

struct LocalShape {
  int inverted = 0;
  double worst = std::numeric_limits<double>::infinity();
};

}  // namespace

SmoothingResult smooth_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, double step) {
  SmoothingResult result;
  const int nv = static_cast<int>(quads.V.rows());
  std::vector<std::vector<int>> neighbours(nv), incident(nv);
  for (int f = 0; f < static_cast<int>(quads.faces.size()); ++f) {
    const auto& face = quads.faces[f];
    for (std::size_t k = 0; k < face.size(); ++k) {
      incident[face[k]].push_back(f);
      const int a = face[k], b = face[(k + 1) % face.size()];
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
  }
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }

  const quality::SurfaceProjector projector(surface);
  auto position = [&](int v) -> Eigen::Vector3d { return quads.V.row(v).transpose(); };
  std::vector<Eigen::Vector3d> normal(nv, Eigen::Vector3d::Zero());
  for (int v = 0; v < nv; ++v)
    if (!incident[v].empty()) normal[v] = projector.normal_at(projector.closest_point(position(v)));

  auto corner_jacobian = [&](const std::vector<int>& face, std::size_t k) {
    const std::size_t n = face.size();
    const Eigen::Vector3d p = position(face[k]);
    const Eigen::Vector3d e1 = position(face[(k + 1) % n]) - p, e2 = position(face[(k + n - 1) % n]) - p;
    const double lengths = e1.norm() * e2.norm();
    return lengths > 0 ? e1.cross(e2).dot(normal[face[k]]) / lengths : 0.0;
  };
  auto shape_around = [&](int v) {
    LocalShape s;
    for (int f : incident[v])
      for (std::size_t k = 0; k < quads.faces[f].size(); ++k) {
        const double j = corner_jacobian(quads.faces[f], k);
        s.inverted += j <= 0;
        s.worst = std::min(s.worst, j);
      }
    return s;
  };
  auto count_inverted = [&] {
    long count = 0;
    for (const auto& face : quads.faces)
      for (std::size_t k = 0; k < face.size(); ++k) count += corner_jacobian(face, k) <= 0;
    return count;
  };

  // The vertices within kRadius edges of a quad with an inverted corner.
  auto near_defects = [&] {
    std::vector<int> distance(nv, -1), frontier;
    for (const auto& face : quads.faces)
      for (std::size_t k = 0; k < face.size(); ++k)
        if (corner_jacobian(face, k) <= 0)
          for (int v : face)
            if (distance[v] < 0) {
              distance[v] = 0;
              frontier.push_back(v);
            }
    for (std::size_t i = 0; i < frontier.size(); ++i)
      if (distance[frontier[i]] < kRadius)
        for (int w : neighbours[frontier[i]])
          if (distance[w] < 0) {
            distance[w] = distance[frontier[i]] + 1;
            frontier.push_back(w);
          }
    std::sort(frontier.begin(), frontier.end());
    return frontier;
  };

  result.inverted_before = count_inverted();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    const std::vector<int> region = near_defects();
    if (region.empty()) break;
    for (int v : region) {
      if (neighbours[v].empty()) continue;
      const Eigen::Vector3d p = position(v);
      Eigen::Vector3d target = Eigen::Vector3d::Zero();
      for (int w : neighbours[v]) target += position(w);
      target /= static_cast<double>(neighbours[v].size());
      Eigen::Vector3d d = target - p;
      d -= d.dot(normal[v]) * normal[v];
      const quality::ClosestPoint moved = projector.closest_point(p + step * d);
      const LocalShape before = shape_around(v);
      const Eigen::Vector3d old_normal = normal[v];
      quads.V.row(v) = moved.point.transpose();
      normal[v] = projector.normal_at(moved);
      const LocalShape after = shape_around(v);
      if (after.inverted < before.inverted ||
          (after.inverted == before.inverted && after.worst >= std::min(before.worst, kAcceptableJacobian))) {
        ++result.moves;
      } else {
        quads.V.row(v) = p.transpose();
        normal[v] = old_normal;
      }
    }
  }
  result.inverted_after = count_inverted();
  return result;
}

}  // namespace ssq::remesh
