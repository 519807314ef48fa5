#include "ssq/laplacian/mass.h"

#include <Eigen/Geometry>
#include <vector>

#include "ssq/laplacian/stiffness.h"

namespace ssq::laplacian {

Eigen::SparseMatrix<double> mass_matrix(const mesh::TriMesh& mesh, MassKind kind) {
  const int n = mesh.num_vertices();
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(n);
  if (kind == MassKind::Degree) {
    for (int v = 0; v < n; ++v) mass[v] = mesh.valence(v);
  } else {
    for (int f = 0; f < mesh.num_faces(); ++f) {
      const double area = mesh.face_area(f);
      if (kind == MassKind::Barycentric) {
        for (int k = 0; k < 3; ++k) mass[mesh.F()(f, k)] += area / 3;
        continue;
      }
      // Meyer et al. 2003, "mixed" area: the Voronoi share when the triangle is
      // not obtuse, otherwise half the area to the obtuse corner, a quarter to the others.
      Eigen::Vector3d p[3];
      for (int k = 0; k < 3; ++k) p[k] = mesh.position(mesh.F()(f, k));
      int obtuse = -1;
      for (int k = 0; k < 3; ++k)
        if ((p[(k + 1) % 3] - p[k]).dot(p[(k + 2) % 3] - p[k]) < 0) obtuse = k;
      if (obtuse >= 0) {
        for (int k = 0; k < 3; ++k) mass[mesh.F()(f, k)] += (k == obtuse ? 0.5 : 0.25) * area;
        continue;
      }
      // Voronoi region of corner k: (|e_ij|² cot(angle at l) + |e_il|² cot(angle at j)) / 8.
      for (int k = 0; k < 3; ++k) {
        const int h = 3 * f + k;  // from corner k to k+1; opposite corner k+2
        const double cot_opposite = cotangent_opposite(mesh, h);
        const double length2 = (p[(k + 1) % 3] - p[k]).squaredNorm();
        mass[mesh.F()(f, k)] += length2 * cot_opposite / 8;
        mass[mesh.F()(f, (k + 1) % 3)] += length2 * cot_opposite / 8;
      }
    }
  }
  Eigen::SparseMatrix<double> M(n, n);
  std::vector<Eigen::Triplet<double>> diagonal;
  diagonal.reserve(n);
  for (int v = 0; v < n; ++v) diagonal.emplace_back(v, v, mass[v]);
  M.setFromTriplets(diagonal.begin(), diagonal.end());
  return M;
}

}  // namespace ssq::laplacian
