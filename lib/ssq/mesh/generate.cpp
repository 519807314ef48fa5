#include "ssq/mesh/generate.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "ssq/util/errors.h"

namespace ssq::mesh {
namespace {

TriMesh from_lists(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles) {
  Vertices V(static_cast<int>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) V.row(static_cast<int>(i)) = points[i].transpose();
  Faces F(static_cast<int>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) F(static_cast<int>(t), k) = triangles[t][k];
  return TriMesh(std::move(V), std::move(F));
}

void require(bool condition, const std::string& what) {
  if (!condition) throw UsageError(what);
}

}  // namespace

TriMesh make_icosphere(int subdivisions, double radius) {
  require(subdivisions >= 0 && subdivisions <= 8, "icosphere subdivisions must be in [0, 8]");
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> points = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                         {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                         {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& p : points) p.normalize();
  std::vector<std::array<int, 3>> triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                               {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      points.push_back((points[a] + points[b]).normalized());
      return midpoint[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(triangles.size() * 4);
    for (const auto& t : triangles) {
      int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    triangles = std::move(finer);
  }
  for (auto& p : points) p *= radius;
  return from_lists(points, triangles);
}

TriMesh make_torus(int n_major, int n_minor, double major_radius, double minor_radius) {
  require(n_major >= 3 && n_minor >= 3, "torus needs at least 3 samples in each direction");
  require(minor_radius > 0 && major_radius > minor_radius, "torus radii must satisfy 0 < r < R");
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(n_major) * n_minor);
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const double u = 2 * M_PI * i / n_major, v = 2 * M_PI * j / n_minor;
      const double ring = major_radius + minor_radius * std::cos(v);
      points.emplace_back(ring * std::cos(u), ring * std::sin(u), minor_radius * std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + n_major) % n_major) * n_minor + (j + n_minor) % n_minor; };
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      // (∂u × ∂v) points outwards, so (i,j) → (i+1,j) → (i+1,j+1) is counter-clockwise seen from outside.
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_lists(points, triangles);
}

TriMesh make_grid(int n) {
  require(n >= 2, "grid needs at least 2 vertices per side");
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) points.emplace_back(double(i) / (n - 1), double(j) / (n - 1), 0.0);
  std::vector<std::array<int, 3>> triangles;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  return from_lists(points, triangles);
}

TriMesh make_genus_surface(int genus, int resolution) {
  require(genus >= 0 && genus <= 64, "genus must be in [0, 64]");
  require(resolution >= 2 && resolution <= 64, "resolution must be in [2, 64]");
  // A slab of (2g+1) × 3 × 1 unit cells with a square hole in cells (2i+1, 1):
  // axis-aligned holes one cell apart keep the voxel surface manifold.
  const int r = resolution;
  const int nx = (2 * genus + 1) * r, ny = 3 * r, nz = r;
  auto solid = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return false;
    const int cx = i / r, cy = j / r;
    return !(cy == 1 && cx % 2 == 1);
  };
  std::map<std::array<int, 3>, int> lattice_id;
  std::vector<Eigen::Vector3d> points;
  auto vertex = [&](int i, int j, int k) {
    std::array<int, 3> key{i, j, k};
    auto it = lattice_id.find(key);
    if (it != lattice_id.end()) return it->second;
    points.emplace_back(double(i) / r, double(j) / r, double(k) / r);
    return lattice_id[key] = static_cast<int>(points.size()) - 1;
  };
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        if (!solid(i, j, k)) continue;
        const int cell[3] = {i, j, k};
        for (int axis = 0; axis < 3; ++axis)
          for (int sign : {-1, 1}) {
            int neighbour[3] = {i, j, k};
            neighbour[axis] += sign;
            if (solid(neighbour[0], neighbour[1], neighbour[2])) continue;
            // Corners in the (b, c) plane; b × c = axis, so this order faces +axis.
            const int b = (axis + 1) % 3, c = (axis + 2) % 3;
            const int offsets[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            int quad[4];
            for (int q = 0; q < 4; ++q) {
              int p[3] = {cell[0], cell[1], cell[2]};
              p[axis] += sign > 0 ? 1 : 0;
              p[b] += offsets[q][0];
              p[c] += offsets[q][1];
              quad[q] = vertex(p[0], p[1], p[2]);
            }
            if (sign < 0) std::swap(quad[1], quad[3]);
            // Alternate the diagonal so that the triangulation has no preferred direction.
            if ((i + j + k) % 2 == 0) {
              triangles.push_back({quad[0], quad[1], quad[2]});
              triangles.push_back({quad[0], quad[2], quad[3]});
            } else {
              triangles.push_back({quad[1], quad[2], quad[3]});
              triangles.push_back({quad[1], quad[3], quad[0]});
            }
          }
      }
  TriMesh mesh = from_lists(points, triangles);
  // Taubin λ|μ smoothing rounds the voxel steps without shrinking the slab.
  Vertices V = mesh.V();
  std::vector<std::vector<int>> rings(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) rings[v] = mesh.one_ring(v);
  for (int iteration = 0; iteration < 2 * 4 * r; ++iteration) {
    const double factor = iteration % 2 == 0 ? 0.6307 : -0.6732;
    Vertices next = V;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for (int w : rings[v]) mean += V.row(w);
      mean /= static_cast<double>(rings[v].size());
      next.row(v) = V.row(v) + factor * (mean - V.row(v));
    }
    V = next;
  }
  mesh.set_positions(V);
  return mesh;
}

}  // namespace ssq::mesh
