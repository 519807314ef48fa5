#include "ssq/mesh/signed_volume.h"

#include <cmath>

namespace ssq::mesh {
namespace {

// The first vertex of each component.
std::vector<int> component_apexes(const TriMesh& mesh) {
  std::vector<int> apex(mesh.num_components(), -1);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (apex[mesh.component(v)] < 0) apex[mesh.component(v)] = v;
  return apex;
}

// The winding number at p of the faces of every component but `excluded`:
// the solid angle they subtend, signed by their orientation, over 4π.
double winding_number(const TriMesh& mesh, const Eigen::Vector3d& p, int excluded) {
  double solid_angle = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (mesh.component(mesh.F()(f, 0)) == excluded) continue;
    const Eigen::Vector3d a = mesh.position(mesh.F()(f, 0)) - p, b = mesh.position(mesh.F()(f, 1)) - p,
                          c = mesh.position(mesh.F()(f, 2)) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    solid_angle += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return solid_angle / (4 * M_PI);
}

}  // namespace

std::vector<double> component_signed_volumes(const TriMesh& mesh) {
  // Tetrahedra from a vertex of the component rather than from the origin:
  // far from the origin the per-face terms would cancel in large magnitudes.
  const std::vector<int> apex = component_apexes(mesh);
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

std::vector<int> inside_out_components(const TriMesh& mesh) {
  const std::vector<double> volume = component_signed_volumes(mesh);
  const std::vector<int> apex = component_apexes(mesh);
  std::vector<int> out;
  for (int k = 0; k < mesh.num_components(); ++k)
    if (volume[k] < 0 && (mesh.num_components() == 1 || winding_number(mesh, mesh.position(apex[k]), k) < 0.5))
      out.push_back(k);
  return out;
}

}  // namespace ssq::mesh
