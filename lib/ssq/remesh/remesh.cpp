#include "ssq/remesh/remesh.h"

#include <cmath>
#include <string>

#include "ssq/util/errors.h"

namespace ssq::remesh {

int density_for_faces(long target_faces, int num_patches) {
  if (num_patches <= 0) return 1;
  return std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(target_faces) / num_patches))));
}

RemeshResult remesh(const mesh::TriMesh& mesh, const RemeshInput& input, int density) {
  if (density < 1) throw UsageError("density must be at least 1, got " + std::to_string(density));
  const complex::Complex& c = *input.complex;
  const int N = density;
  const int num_patches = static_cast<int>(c.patches.size());
  // An arc on two sides of one patch is a slit into it, ending at a node of
  // valence 1 (a sphere's lowest harmonics can give one): the corner quad
  // there would have both its side neighbours on that one arc, one vertex twice.
  for (int p = 0; p < num_patches; ++p)
    for (int k = 0; k < 4; ++k)
      for (int l = k + 1; l < 4; ++l)
        if (c.patches[p].arcs[k] == c.patches[p].arcs[l])
          throw InputError("patch " + std::to_string(p) + " has arc " + std::to_string(c.patches[p].arcs[k]) +
                           " on two of its sides (a node of valence 1): its grid would fold onto itself");
  const param::ChartLocator locator(mesh, *input.charts, input.sides);
  for (int p = 0; p < num_patches; ++p)
    if (!locator.covered(p)) throw InputError("patch " + std::to_string(p) + " has no triangle in its chart");

  RemeshResult result;
  std::vector<Eigen::Vector3d> points;
  auto sample = [&](int patch, const Eigen::Vector2d& st) {
    const auto hit = locator.locate(patch, st);
    ++result.samples;
    if (!hit.inside) ++result.uncovered_samples;
    points.push_back(locator.position(hit));
    return static_cast<int>(points.size()) - 1;
  };
  // Nodes: their mesh vertex.
  std::vector<int> node_id(c.nodes.size());
  for (std::size_t n = 0; n < c.nodes.size(); ++n) {
    points.push_back(mesh.position(c.nodes[n].vertex));
    node_id[n] = static_cast<int>(points.size()) - 1;
  }
  // Arc samples m = 1..N−1 along the arc, located in the chart of the patch
  // whose side runs along it (sample m sits at m/N from that side's start).
  std::vector<std::vector<int>> arc_ids(c.arcs.size());
  for (int p = 0; p < num_patches; ++p)
    for (int k = 0; k < 4; ++k) {
      if (!input.side_forward[4 * p + k]) continue;
      auto& ids = arc_ids[c.patches[p].arcs[k]];
      ids.assign(N + 1, -1);
      for (int m = 1; m < N; ++m) {
        const double s = static_cast<double>(m) / N;
        ids[m] = sample(p, (1 - s) * param::square_corner(k) + s * param::square_corner(k + 1));
      }
    }
  for (std::size_t a = 0; a < c.arcs.size(); ++a)
    if (arc_ids[a].empty()) throw InputError("arc " + std::to_string(a) + " is not a side of any patch");

  for (int p = 0; p < num_patches; ++p) {
    const auto& patch = c.patches[p];
    // Grid point (i, j) of this patch, i along s, j along t.
    std::vector<int> grid(static_cast<std::size_t>(N + 1) * (N + 1), -1);
    auto at = [&](int i, int j) -> int& { return grid[static_cast<std::size_t>(j) * (N + 1) + i]; };
    at(0, 0) = node_id[patch.nodes[0]];
    at(N, 0) = node_id[patch.nodes[1]];
    at(N, N) = node_id[patch.nodes[2]];
    at(0, N) = node_id[patch.nodes[3]];
    for (int m = 1; m < N; ++m) {
      // Side k, position m from its start corner; the arc index follows the arc's direction.
      auto side_point = [&](int k) {
        const int arc_index = input.side_forward[4 * p + k] ? m : N - m;
        return arc_ids[patch.arcs[k]][arc_index];
      };
      at(m, 0) = side_point(0);
      at(N, m) = side_point(1);
      at(N - m, N) = side_point(2);
      at(0, N - m) = side_point(3);
    }
    for (int j = 1; j < N; ++j)
      for (int i = 1; i < N; ++i)
        at(i, j) = sample(p, Eigen::Vector2d(static_cast<double>(i) / N, static_cast<double>(j) / N));
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) {
        result.quads.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        result.face_patch.push_back(p);
      }
  }
  result.quads.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) result.quads.V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return result;
}

}  // namespace ssq::remesh
