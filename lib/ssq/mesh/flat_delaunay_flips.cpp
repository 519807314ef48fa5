#include "ssq/mesh/flat_delaunay_flips.h"

#include <array>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <vector>

#include "ssq/mesh/face_editing.h"

namespace ssq::mesh {
namespace {

double angle_at(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
  const Eigen::Vector3d u = q - p, v = r - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

FlipResult flip_flat_edges_to_delaunay(const TriMesh& mesh, double max_dihedral_degrees) {
  FaceList faces = face_list(mesh);
  std::unordered_map<std::uint64_t, std::array<int, 2>> edge_faces;  // the two faces of an interior edge
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = edge_faces.try_emplace(edge_key(faces[f][k], faces[f][(k + 1) % 3]), std::array<int, 2>{f, -1});
      if (!inserted) it->second[1] = f;
    }
  auto position = [&](int v) { return mesh.position(v); };
  auto normal = [&](int f) {
    return (position(faces[f][1]) - position(faces[f][0])).cross(position(faces[f][2]) - position(faces[f][0])).normalized();
  };
  // The corner of face f opposite its edge {a, b}, and whether f runs a → b.
  auto opposite = [&](int f, int a, int b, bool& forward) {
    for (int k = 0; k < 3; ++k)
      if (faces[f][k] != a && faces[f][k] != b) {
        forward = faces[f][(k + 1) % 3] == a;
        return faces[f][k];
      }
    return -1;
  };

  std::deque<std::pair<int, int>> queue;
  for (int h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.twin(h) >= 0 && mesh.tail(h) < mesh.head(h)) queue.emplace_back(mesh.tail(h), mesh.head(h));
  FlipResult result;
  const long limit = 20L * static_cast<long>(queue.size()) + 1000;  // Lawson's flips terminate; a guard against rounding
  const double cos_limit = std::cos(max_dihedral_degrees * M_PI / 180.0);
  while (!queue.empty() && result.flips < limit) {
    int a = queue.front().first, b = queue.front().second;
    queue.pop_front();
    const auto found = edge_faces.find(edge_key(a, b));
    if (found == edge_faces.end() || found->second[1] < 0) continue;
    int f = found->second[0], g = found->second[1];
    bool f_forward = false, g_forward = false;
    const int c = opposite(f, a, b, f_forward), d = opposite(g, a, b, g_forward);
    if (!f_forward) std::swap(a, b);  // now f = (a, b, c) and g = (b, a, d), counter-clockwise
    if (c == d || edge_faces.count(edge_key(c, d))) continue;
    if (!(normal(f).dot(normal(g)) >= cos_limit)) continue;
    if (angle_at(position(c), position(a), position(b)) + angle_at(position(d), position(a), position(b)) <= M_PI * (1 + 1e-12))
      continue;
    faces[f] = {a, d, c};
    faces[g] = {d, b, c};
    edge_faces.erase(edge_key(a, b));
    edge_faces[edge_key(c, d)] = {f, g};
    for (int& h : edge_faces[edge_key(b, c)])
      if (h == f) h = g;
    for (int& h : edge_faces[edge_key(a, d)])
      if (h == g) h = f;
    ++result.flips;
    for (const auto& [x, y] : {std::pair{a, d}, {d, b}, {b, c}, {c, a}}) queue.emplace_back(x, y);
  }
  result.mesh = TriMesh(mesh.V(), to_faces(faces));
  return result;
}

}  // namespace ssq::mesh
