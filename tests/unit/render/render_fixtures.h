#pragma once
// Meshes and layers with known pictures, shared by the render tests.
#include <cmath>
#include <vector>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/generate.h"
#include "ssq/render/scene.h"

namespace ssq::test {

inline render::RenderMesh render_mesh_of(const mesh::TriMesh& m) {
  return render::make_render_mesh(io::to_soup(m), "test mesh");
}

// The cube [−1, 1]³ as six outward quads.
inline mesh::PolygonSoup cube_soup() {
  mesh::PolygonSoup soup;
  soup.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) soup.V.row(i) << (i & 1 ? 1 : -1), (i & 2 ? 1 : -1), (i & 4 ? 1 : -1);
  soup.faces = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return soup;
}

// Σ alpha over the picture: the covered area in pixels (with a transparent background).
inline double covered_pixels(const render::Image& image) {
  double sum = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) sum += image.at(x, y)[3];
  return sum;
}

inline double luminance(const render::Color& c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b; }

// A path along mesh edges from a to b: greedy steps to the neighbour nearest to b.
inline std::vector<int> edge_path(const mesh::TriMesh& m, int a, int b) {
  std::vector<int> path{a};
  while (path.back() != b) {
    int here = path.back(), best = -1;
    double best_distance = (m.position(here) - m.position(b)).norm();
    for (int w : m.one_ring(here)) {
      double d = (m.position(w) - m.position(b)).norm();
      if (d < best_distance) {
        best_distance = d;
        best = w;
      }
    }
    if (best < 0) break;  // stuck (does not happen on a convex sphere)
    path.push_back(best);
  }
  return path;
}

// The vertex with the largest coordinate along `direction`.
inline int extreme_vertex(const mesh::TriMesh& m, const Eigen::Vector3d& direction) {
  int best = 0;
  for (int v = 1; v < m.num_vertices(); ++v)
    if (m.position(v).dot(direction) > m.position(best).dot(direction)) best = v;
  return best;
}

}  // namespace ssq::test
