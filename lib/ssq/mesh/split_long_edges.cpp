#include "ssq/mesh/split_long_edges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "ssq/mesh/face_editing.h"

namespace ssq::mesh {

SplitResult split_long_edges(const TriMesh& mesh, double max_length) {
  if (!(max_length > 0)) throw std::invalid_argument("split_long_edges: max_length must be positive");
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < mesh.num_vertices(); ++v) points.push_back(mesh.position(v));
  FaceList faces = face_list(mesh);
  // Each edge's faces (one or two: the mesh may have a boundary).
  std::unordered_map<std::uint64_t, std::vector<int>> edge_faces;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) edge_faces[edge_key(faces[f][k], faces[f][(k + 1) % 3])].push_back(f);

  // Longest first; ties by the vertex pair, so the result does not depend on hashing.
  using Entry = std::tuple<double, int, int>;
  std::priority_queue<Entry> queue;
  auto offer = [&](int a, int b) {
    const double length = (points[a] - points[b]).norm();
    if (length > max_length) queue.emplace(length, std::min(a, b), std::max(a, b));
  };
  for (int v = 0; v < mesh.num_vertices(); ++v)
    for (int h : mesh.outgoing_halfedges(v))
      if (mesh.head(h) > v || mesh.is_boundary_halfedge(h)) offer(v, mesh.head(h));

  SplitResult result;
  while (!queue.empty()) {
    const int a = std::get<1>(queue.top()), b = std::get<2>(queue.top());
    queue.pop();
    const auto found = edge_faces.find(edge_key(a, b));
    if (found == edge_faces.end()) continue;  // split already (queued twice)
    const std::vector<int> around = std::move(found->second);
    edge_faces.erase(found);
    const int m = static_cast<int>(points.size());
    points.push_back(0.5 * (points[a] + points[b]));
    ++result.splits;
    for (int f : around) {
      // f = (x, y, c) with x → y the split edge in f's orientation becomes
      // (x, m, c) and a new face (m, y, c).
      int k = 0;
      while (!((faces[f][k] == a && faces[f][(k + 1) % 3] == b) || (faces[f][k] == b && faces[f][(k + 1) % 3] == a))) ++k;
      const int x = faces[f][k], y = faces[f][(k + 1) % 3], c = faces[f][(k + 2) % 3];
      const int g = static_cast<int>(faces.size());
      faces[f] = {x, m, c};
      faces.push_back({m, y, c});
      edge_faces[edge_key(x, m)].push_back(f);
      edge_faces[edge_key(m, y)].push_back(g);
      auto& middle = edge_faces[edge_key(m, c)];
      middle.push_back(f);
      middle.push_back(g);
      for (int& h : edge_faces[edge_key(y, c)])
        if (h == f) h = g;
      offer(m, c);
    }
    offer(a, m);
    offer(m, b);
  }

  Vertices V(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  result.mesh = TriMesh(std::move(V), to_faces(faces));
  return result;
}

double long_edge_length(const TriMesh& mesh, long target_faces, double factor) {
  if (target_faces <= 0) throw std::invalid_argument("long_edge_length: target_faces must be positive");
  return factor * std::sqrt(mesh.surface_area() / static_cast<double>(target_faces));
}

double longest_edge_length(const TriMesh& mesh) {
  double longest = 0;
  for (int h = 0; h < mesh.num_halfedges(); ++h)
    longest = std::max(longest, (mesh.position(mesh.head(h)) - mesh.position(mesh.tail(h))).norm());
  return longest;
}

double long_triangle_area_fraction(const TriMesh& mesh, double length) {
  double total = 0, long_area = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double area = mesh.face_area(f);
    total += area;
    for (int k = 0; k < 3; ++k)
      if ((mesh.position(mesh.F()(f, k)) - mesh.position(mesh.F()(f, (k + 1) % 3))).norm() > length) {
        long_area += area;
        break;
      }
  }
  return total > 0 ? long_area / total : 0.0;
}

bool is_coarse_tessellation(const TriMesh& mesh, double length) {
  return long_triangle_area_fraction(mesh, length) >= kCoarseTessellation;
}

}  // namespace ssq::mesh
