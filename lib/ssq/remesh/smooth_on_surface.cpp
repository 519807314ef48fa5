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
// Vertices this many edges from a defective quad are moved.
constexpr int kRadius = 2;

struct LocalShape {
  int defects = 0;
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
  // Inverted corners and flipped faces among `faces`, and their worst corner.
  auto shape_of = [&](const std::vector<int>& faces) {
    LocalShape s;
    for (int f : faces) {
      for (std::size_t k = 0; k < quads.faces[f].size(); ++k) {
        const double j = corner_jacobian(quads.faces[f], k);
        s.defects += j <= 0;
        s.worst = std::min(s.worst, j);
      }
      s.defects += projector.opposes(quads.V, quads.faces[f]);  // flipped, as ssq-quality decides it
    }
    return s;
  };
  // Defects per face, kept up to date as vertices move (a move changes only the faces around it).
  std::vector<int> face_defects(quads.faces.size());
  for (std::size_t f = 0; f < face_defects.size(); ++f) face_defects[f] = shape_of({static_cast<int>(f)}).defects;
  auto total_defects = [&] {
    long total = 0;
    for (int d : face_defects) total += d;
    return total;
  };

  // The vertices within kRadius edges of a flipped quad or one with an inverted corner.
  auto near_defects = [&] {
    std::vector<int> distance(nv, -1), frontier;
    for (std::size_t f = 0; f < face_defects.size(); ++f)
      if (face_defects[f] > 0)
        for (int v : quads.faces[f])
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

  result.defects_before = total_defects();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    const std::vector<int> region = near_defects();
    if (region.empty()) break;
    for (int v : region) {
      if (neighbours[v].empty()) continue;
      const Eigen::Vector3d p = position(v);
      Eigen::Vector3d target = Eigen::Vector3d::Zero();
      for (int w : neighbours[v]) target += position(w);
      target /= static_cast<double>(neighbours[v].size());
      auto tangential = [&](Eigen::Vector3d d) { return Eigen::Vector3d(d - d.dot(normal[v]) * normal[v]); };
      // Candidate moves: the smoothing step, and shorter or longer ones and
      // steps towards each neighbour, which can untangle a fold the mean cannot.
      const Eigen::Vector3d d = tangential(target - p);
      std::vector<Eigen::Vector3d> moves = {step * d, d, 0.25 * d};
      for (int w : neighbours[v]) moves.push_back(0.5 * tangential(position(w) - p));
      const LocalShape before = shape_of(incident[v]);
      const Eigen::Vector3d old_normal = normal[v];
      LocalShape best = before;
      Eigen::Vector3d best_point = p, best_normal = old_normal;
      bool found = false;
      for (const Eigen::Vector3d& move : moves) {
        const quality::ClosestPoint moved = projector.closest_point(p + move);
        quads.V.row(v) = moved.point.transpose();
        normal[v] = projector.normal_at(moved);
        const LocalShape after = shape_of(incident[v]);
        const bool acceptable = after.defects < before.defects ||
                                (after.defects == before.defects &&
                                 after.worst >= std::min(before.worst, kAcceptableJacobian));
        // The first acceptable move (the plain smoothing step when it is), unless a later one leaves fewer defects.
        if (acceptable && (!found || after.defects < best.defects)) {
          best = after;
          best_point = moved.point;
          best_normal = normal[v];
          found = true;
        }
        if (found && best.defects == 0) break;
      }
      quads.V.row(v) = best_point.transpose();
      normal[v] = best_normal;
      result.moves += found;
      if (found)
        for (int f : incident[v]) face_defects[f] = shape_of({f}).defects;
    }
  }
  result.defects_after = total_defects();
  return result;
}

}  // namespace ssq::remesh
