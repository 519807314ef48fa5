#include "ssq/mesh/components.h"

namespace ssq::mesh {

std::vector<Component> split_components(const TriMesh& mesh) {
  std::vector<Component> out(mesh.num_components());
  std::vector<int> local(mesh.num_vertices()), counts(out.size(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) local[v] = counts[mesh.component(v)]++;
  for (std::size_t c = 0; c < out.size(); ++c) out[c].soup.V.resize(counts[c], 3);
  for (int v = 0; v < mesh.num_vertices(); ++v) out[mesh.component(v)].soup.V.row(local[v]) = mesh.V().row(v);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Component& c = out[mesh.component(mesh.F()(f, 0))];
    c.area += mesh.face_area(f);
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
