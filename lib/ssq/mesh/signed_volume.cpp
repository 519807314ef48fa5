#include "ssq/mesh/signed_volume.h"

namespace ssq::mesh {

std::vector<double> component_signed_volumes(const TriMesh& mesh) {
  // Tetrahedra from a vertex of the component rather than from the origin:
  // far from the origin the per-face terms would cancel in large magnitudes.
  std::vector<int> apex(mesh.num_components(), -1);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (apex[mesh.component(v)] < 0) apex[mesh.component(v)] = v;
  std::vector<double> volume(mesh.num_components(), 0.0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int k = mesh.component(mesh.F()(f, 0));
    const Eigen::Vector3d o = mesh.position(apex[k]);
    const Eigen::Vector3d pa = mesh.position(mesh.F()(f, 0)) - o, pb = mesh.position(mesh.F()(f, 1)) - o,
                          pc = mesh.position(mesh.F()(f, 2)) - o;
    volume[k] += pa.dot(pb.cross(pc)) / 6.0;
  }
  return volume;
}

}  // namespace ssq::mesh
