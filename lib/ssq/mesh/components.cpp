#include "ssq/mesh/components.h"

#include <numeric>

namespace ssq::mesh {

std::vector<Component> split_components(const TriMesh& mesh) {
  const int nv = mesh.num_vertices();
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 1; k < 3; ++k) {
      const int a = root(mesh.F()(f, 0)), b = root(mesh.F()(f, k));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the lowest vertex
    }
  std::vector<int> component(nv, -1), local(nv, -1), counts;
  for (int v = 0; v < nv; ++v) {
    const int r = root(v);
    if (component[r] < 0) component[r] = static_cast<int>(counts.size()), counts.push_back(0);
    component[v] = component[r];
    local[v] = counts[component[v]]++;
  }
  std::vector<Component> out(counts.size());
  for (std::size_t c = 0; c < out.size(); ++c) out[c].soup.V.resize(counts[c], 3);
  for (int v = 0; v < nv; ++v) out[component[v]].soup.V.row(local[v]) = mesh.V().row(v);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Component& c = out[component[mesh.F()(f, 0)]];
    const Eigen::Vector3d a = mesh.position(mesh.F()(f, 0)), b = mesh.position(mesh.F()(f, 1)),
                          d = mesh.position(mesh.F()(f, 2));
    c.area += 0.5 * (b - a).cross(d - a).norm();
    c.soup.faces.push_back({local[mesh.F()(f, 0)], local[mesh.F()(f, 1)], local[mesh.F()(f, 2)]});
  }
  return out;
}

PolygonSoup concatenate(const std::vector<PolygonSoup>& parts) {
  PolygonSoup out;
  Eigen::Index rows = 0;
  for (const PolygonSoup& p : parts) rows += p.V.rows();
  out.V.resize(rows, 3);
  int offset = 0;
  for (const PolygonSoup& p : parts) {
    out.V.middleRows(offset, p.V.rows()) = p.V;
    for (std::vector<int> face : p.faces) {
      for (int& v : face) v += offset;
      out.faces.push_back(std::move(face));
    }
    offset += static_cast<int>(p.V.rows());
  }
  return out;
}

}  // namespace ssq::mesh
