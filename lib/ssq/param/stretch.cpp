#include "ssq/param/stretch.h"

#include <algorithm>
#include <cmath>

namespace ssq::param {

namespace {
constexpr double kStretchCap = 10;
}  // namespace

Stretch measure_stretch(const Atlas& atlas) {
  const mesh::TriMesh& mesh = atlas.mesh();
  const int nf = mesh.num_faces();
  std::vector<double> face_stretch(nf, -1), face_area(nf, 0);
  for (int f = 0; f < nf; ++f) {
    const auto [jacobian, area] = chart_jacobian(atlas, f);
    face_area[f] = area;
    // The chart-to-surface map's derivative is the inverse of the chart map's.
    if (jacobian && jacobian->determinant() > 0) face_stretch[f] = std::sqrt(jacobian->inverse().squaredNorm() / 2);
  }
  // A triangle squeezed to almost nothing in its chart has an unbounded
  // stretch that would decide the mean alone: capped at 10 times the median.
  std::vector<double> finite;
  for (double s : face_stretch)
    if (s >= 0) finite.push_back(s);
  double cap = 0;
  if (!finite.empty()) {
    std::nth_element(finite.begin(), finite.begin() + finite.size() / 2, finite.end());
    cap = kStretchCap * finite[finite.size() / 2];
  }
  Stretch out;
  out.vertex.assign(mesh.num_vertices(), 0);
  std::vector<double> vertex_area(mesh.num_vertices(), 0);
  double total = 0, weighted = 0;
  for (int f = 0; f < nf; ++f) {
    if (face_stretch[f] < 0) continue;
    const double s = std::min(face_stretch[f], cap);
    total += face_area[f];
    weighted += face_area[f] * s * s;
    for (int k = 0; k < 3; ++k) {
      out.vertex[mesh.F()(f, k)] += face_area[f] * s * s;
      vertex_area[mesh.F()(f, k)] += face_area[f];
    }
  }
  for (int v = 0; v < mesh.num_vertices(); ++v)
    out.vertex[v] = vertex_area[v] > 0 ? std::sqrt(out.vertex[v] / vertex_area[v]) : 1;
  out.mean = total > 0 ? std::sqrt(weighted / total) : 0;
  return out;
}

EdgeWeights divide_by_stretch(const mesh::TriMesh& mesh, const EdgeWeights& weights, const std::vector<double>& stretch,
                              double exponent) {
  EdgeWeights out = weights;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const mesh::HalfedgeFan fan = mesh.outgoing_halfedges(v);
    double sum = 0;
    for (int h : fan) sum += out.weight[h] /= std::pow(std::max(stretch[mesh.head(h)], 1e-300), exponent);
    for (int h : fan) out.weight[h] /= sum;
  }
  return out;
}

}  // namespace ssq::param
