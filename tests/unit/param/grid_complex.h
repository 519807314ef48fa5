#pragma once
// Hand-built complexes on the generated torus, for the parameterization and
// remeshing tests: nodes on a regular sub-grid of the torus's (i, j) grid,
// optionally with one arc rerouted so that it merges with another.
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::test {

// \pre the mesh is mesh::make_torus(n, n); step divides n, n/step even.
// Nodes at (I·step, J·step), a checkerboard of minima and maxima (a quasi-dual
// complex: arcs join a minimum and a maximum); patch (I, J) has corners
// (I,J), (I+1,J), (I+1,J+1), (I,J+1), counter-clockwise from outside.
// With `merge`, the arc from node (1,1) to (2,1) first runs two edges along
// the arc from (1,1) to (1,2), then detours two rows up before coming down.
inline complex::Complex torus_grid_complex(const mesh::TriMesh& mesh, int n, int step, bool merge = false) {
  const int m = n / step;
  auto vid = [&](int i, int j) { return ((i % n + n) % n) * n + (j % n + n) % n; };
  auto node = [&](int I, int J) { return ((I % m + m) % m) * m + (J % m + m) % m; };
  complex::Complex c;
  c.kind = complex::ComplexKind::Dual;
  c.mesh_vertices = mesh.num_vertices();
  for (int I = 0; I < m; ++I)
    for (int J = 0; J < m; ++J)
      c.nodes.push_back({vid(I * step, J * step), (I + J) % 2 ? complex::NodeType::Max : complex::NodeType::Min, 1});
  auto arc_dir = [&](int I, int J, int di, int dj) {
    complex::Arc a;
    a.nodes = {node(I, J), node(I + di, J + dj)};
    for (int s = 0; s <= step; ++s) a.path.push_back(vid(I * step + s * di, J * step + s * dj));
    return a;
  };
  // Arc ids: horizontal (I,J)→(I+1,J) at 2·node(I,J), vertical (I,J)→(I,J+1) at 2·node(I,J)+1.
  for (int I = 0; I < m; ++I)
    for (int J = 0; J < m; ++J) {
      c.arcs.push_back(arc_dir(I, J, 1, 0));
      c.arcs.push_back(arc_dir(I, J, 0, 1));
    }
  if (merge) {
    auto& a = c.arcs[2 * node(1, 1)];
    const int i0 = step, j0 = step;
    a.path = {vid(i0, j0), vid(i0, j0 + 1), vid(i0, j0 + 2)};
    for (int i = i0 + 1; i <= i0 + step - 1; ++i) a.path.push_back(vid(i, j0 + 2));
    a.path.push_back(vid(i0 + step - 1, j0 + 1));
    a.path.push_back(vid(i0 + step - 1, j0));
    a.path.push_back(vid(i0 + step, j0));
  }
  for (int I = 0; I < m; ++I)
    for (int J = 0; J < m; ++J) {
      complex::Patch p;
      p.nodes = {node(I, J), node(I + 1, J), node(I + 1, J + 1), node(I, J + 1)};
      p.arcs = {2 * node(I, J), 2 * node(I + 1, J) + 1, 2 * node(I, J + 1), 2 * node(I, J) + 1};
      c.patches.push_back(p);
    }
  c.vertex_patch.assign(mesh.num_vertices(), 0);
  for (const auto& nd : c.nodes) c.vertex_patch[nd.vertex] = -1;
  return c;
}

}  // namespace ssq::test
