#include "ssq/util/inscribed_disc.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace ssq::util {

std::optional<HalfPlane> half_plane(const Eigen::Vector2d& a, double b) {
  const double length = a.norm();
  if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
  return HalfPlane{a / length, b / length};
}

std::optional<InscribedDisc> largest_inscribed_disc(const std::vector<HalfPlane>& planes) {
  const std::size_t m = planes.size();
  if (m < 3) return std::nullopt;
  // Unbounded exactly when some direction raises every distance, that is when
  // the normals all lie in an open half-plane: a gap of more than π between
  // consecutive normal directions.
  std::vector<double> angles;
  for (const HalfPlane& h : planes) angles.push_back(std::atan2(h.normal.y(), h.normal.x()));
  std::sort(angles.begin(), angles.end());
  double widest_gap = angles.front() + 2 * M_PI - angles.back();
  for (std::size_t i = 1; i < m; ++i) widest_gap = std::max(widest_gap, angles[i] - angles[i - 1]);
  if (widest_gap > M_PI) return std::nullopt;
  double scale = 0;  // for the feasibility tolerance
  for (const HalfPlane& h : planes) scale = std::max(scale, std::abs(h.offset));
  const double slack = 1e-12 * std::max(scale, 1.0);
  std::optional<InscribedDisc> best;
  // A bounded LP in three unknowns whose feasible set holds no line has an
  // optimum where three constraints are tight: try every triple, keep the
  // feasible one with the largest r.
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        Eigen::Matrix3d system;
        Eigen::Vector3d rhs;
        const std::size_t rows[3] = {i, j, k};
        for (int row = 0; row < 3; ++row) {
          const HalfPlane& h = planes[rows[row]];
          system.row(row) << h.normal.x(), h.normal.y(), -1.0;
          rhs(row) = -h.offset;
        }
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(system);
        if (!lu.isInvertible()) continue;
        const Eigen::Vector3d x = lu.solve(rhs);  // (u, r)
        if (!x.allFinite() || (best && !(x.z() > best->radius))) continue;
        bool feasible = true;
        for (const HalfPlane& h : planes)
          if (h.normal.dot(x.head<2>()) + h.offset < x.z() - slack) {
            feasible = false;
            break;
          }
        if (feasible) best = InscribedDisc{x.head<2>(), x.z()};
      }
  return best;
}

}  // namespace ssq::util
