#pragma once
// Quad meshes with known answers for the quality tests.
#include <cmath>
#include <map>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/prepare.h"
#include "ssq/quality/quad_quality.h"

namespace ssq::test {

// Torus of revolution sampled on an n_major × n_minor grid of quads,
// outward oriented: every vertex has valence 4, χ = 0.
inline mesh::PolygonSoup quad_torus(int n_major, int n_minor, double major_radius = 1.0, double minor_radius = 0.35) {
  mesh::PolygonSoup soup;
  soup.V.resize(n_major * n_minor, 3);
  const double two_pi = 2 * 3.14159265358979323846;
  auto index = [&](int i, int j) { return (i % n_major) * n_minor + (j % n_minor); };
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const double theta = two_pi * i / n_major, phi = two_pi * j / n_minor;
      const double ring = major_radius + minor_radius * std::cos(phi);
      soup.V.row(index(i, j)) << ring * std::cos(theta), ring * std::sin(theta), minor_radius * std::sin(phi);
    }
  // ∂/∂θ × ∂/∂φ points outwards, so (i,j) → (i+1,j) → (i+1,j+1) → (i,j+1) is counter-clockwise seen from outside.
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j)
      soup.faces.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
  return soup;
}

// The surface of the cube [-1, 1]³ cut into n × n quads per side, outward
// oriented; with radius > 0 every vertex is pushed onto the sphere of that
// radius (a "cube sphere"). n = 1, radius 0: the plain cube, 8 valence-3 vertices.
inline mesh::PolygonSoup quad_cube(int n, double radius = 0) {
  mesh::PolygonSoup soup;
  std::map<std::array<int, 3>, int> index;
  std::vector<Eigen::Vector3d> positions;
  auto vertex = [&](std::array<int, 3> lattice) {
    auto it = index.find(lattice);
    if (it != index.end()) return it->second;
    Eigen::Vector3d p(2.0 * lattice[0] / n - 1, 2.0 * lattice[1] / n - 1, 2.0 * lattice[2] / n - 1);
    if (radius > 0) p = radius * p.normalized();
    positions.push_back(p);
    return index[lattice] = static_cast<int>(positions.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;  // e_b × e_c = e_axis
    for (int side = 0; side <= 1; ++side)
      for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
          std::vector<int> quad;
          for (auto [du, dv] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
            std::array<int, 3> lattice{};
            lattice[axis] = side * n;
            lattice[b] = u + du;
            lattice[c] = v + dv;
            quad.push_back(vertex(lattice));
          }
          if (side == 0) std::reverse(quad.begin(), quad.end());
          soup.faces.push_back(quad);
        }
  }
  soup.V.resize(static_cast<Eigen::Index>(positions.size()), 3);
  for (std::size_t i = 0; i < positions.size(); ++i) soup.V.row(static_cast<Eigen::Index>(i)) = positions[i].transpose();
  return soup;
}

// The same surface as a checked triangle mesh (quads split as the distance code splits them).
inline mesh::TriMesh triangulated(const mesh::PolygonSoup& quads) {
  mesh::PolygonSoup triangles;
  triangles.V = quads.V;
  for (const auto& t : quality::split_faces(quads).triangles) triangles.faces.push_back({t[0], t[1], t[2]});
  mesh::PreparePolicy policy;
  policy.allow_boundary = true;
  return mesh::prepare_mesh(triangles, "triangulated", policy);
}

}  // namespace ssq::test
