#include "ssq/simplify/qslim.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

#include "ssq/util/errors.h"

namespace ssq::simplify {
namespace {

using Quadric = Eigen::Matrix4d;

struct Candidate {
  double cost;
  int u, v;
  int stamp_u, stamp_v;
  Eigen::Vector3d position;
  bool operator>(const Candidate& o) const { return std::tie(cost, u, v) > std::tie(o.cost, o.u, o.v); }
};

// The bounding box's centre rounded to a multiple of the smallest power of two
// at least the box's diagonal: a far mesh is brought near the origin by a
// shift that subtracts exactly, and a mesh already near it (every centre
// coordinate within half that power) is not moved at all.
Eigen::RowVector3d working_origin(const mesh::Vertices& V) {
  const Eigen::RowVector3d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0)) return Eigen::RowVector3d::Zero();
  const double step = std::exp2(std::ceil(std::log2(diagonal)));
  const Eigen::RowVector3d centre = 0.5 * (lo + hi);
  return (centre / step).array().round().matrix() * step;
}

class Collapser {
 public:
  Collapser(const mesh::TriMesh& mesh, const SimplifyOptions& options)
      : options_(options),
        origin_(working_origin(mesh.V())),
        positions_(mesh.V().rowwise() - origin_),
        faces_(mesh.F()),
        face_alive_(mesh.num_faces(), 1),
        vertex_alive_(mesh.num_vertices(), 1),
        stamp_(mesh.num_vertices(), 0),
        vertex_faces_(mesh.num_vertices()),
        quadric_(mesh.num_vertices(), Quadric::Zero()),
        merged_into_(mesh.num_vertices()),
        alive_vertices_(mesh.num_vertices()) {
    min_cos_ = std::cos(options.max_normal_change_degrees * M_PI / 180.0);
    for (int f = 0; f < mesh.num_faces(); ++f) {
      for (int k = 0; k < 3; ++k) vertex_faces_[faces_(f, k)].push_back(f);
      const Eigen::Vector3d a = point(faces_(f, 0)), b = point(faces_(f, 1)), c = point(faces_(f, 2));
      Eigen::Vector3d n = (b - a).cross(c - a);
      const double twice_area = n.norm();
      if (twice_area == 0) continue;
      n /= twice_area;
      Eigen::Vector4d plane(n.x(), n.y(), n.z(), -n.dot(a));
      const Quadric q = (0.5 * twice_area) * plane * plane.transpose();
      for (int k = 0; k < 3; ++k) quadric_[faces_(f, k)] += q;
    }
    for (int v = 0; v < mesh.num_vertices(); ++v) merged_into_[v] = v;
    for (int h = 0; h < mesh.num_halfedges(); ++h)
      if (mesh.tail(h) < mesh.head(h)) push(mesh.tail(h), mesh.head(h));
  }

  void run(SimplifyResult& result) {
    while (alive_vertices_ > options_.target_vertices && !heap_.empty()) {
      Candidate c = heap_.top();
      heap_.pop();
      if (!vertex_alive_[c.u] || !vertex_alive_[c.v] || stamp_[c.u] != c.stamp_u || stamp_[c.v] != c.stamp_v) continue;
      if (!can_collapse(c.u, c.v, c.position)) continue;
      collapse(c.u, c.v, c.position);
      ++result.collapses;
      result.max_quadric_error = std::max(result.max_quadric_error, c.cost);
    }
    result.reached_target = alive_vertices_ <= options_.target_vertices;
  }

  void extract(SimplifyResult& result) const {
    std::vector<int> new_index(vertex_alive_.size(), -1);
    int count = 0;
    for (std::size_t v = 0; v < vertex_alive_.size(); ++v)
      if (vertex_alive_[v]) new_index[v] = count++;
    mesh::Vertices V(count, 3);
    for (std::size_t v = 0; v < vertex_alive_.size(); ++v)
      if (vertex_alive_[v]) V.row(new_index[v]) = positions_.row(static_cast<int>(v)) + origin_;
    std::vector<int> kept;
    for (int f = 0; f < faces_.rows(); ++f)
      if (face_alive_[f]) kept.push_back(f);
    mesh::Faces F(static_cast<int>(kept.size()), 3);
    for (std::size_t i = 0; i < kept.size(); ++i)
      for (int k = 0; k < 3; ++k) F(static_cast<int>(i), k) = new_index[faces_(kept[i], k)];
    result.mesh = mesh::TriMesh(std::move(V), std::move(F));
    result.fine_to_coarse.resize(vertex_alive_.size());
    for (std::size_t v = 0; v < vertex_alive_.size(); ++v) result.fine_to_coarse[v] = new_index[root(static_cast<int>(v))];
  }

 private:
  Eigen::Vector3d point(int v) const { return positions_.row(v).transpose(); }

  int root(int v) const {
    while (merged_into_[v] != v) v = merged_into_[v];
    return v;
  }

  static double cost_at(const Quadric& q, const Eigen::Vector3d& p) {
    Eigen::Vector4d x(p.x(), p.y(), p.z(), 1.0);
    return std::max(0.0, x.dot(q * x));
  }

  void push(int u, int v) {
    if (u > v) std::swap(u, v);
    const Quadric q = quadric_[u] + quadric_[v];
    const Eigen::Matrix3d A = q.topLeftCorner<3, 3>();
    const Eigen::Vector3d b = q.topRightCorner<3, 1>();
    Candidate c{0, u, v, stamp_[u], stamp_[v], Eigen::Vector3d::Zero()};
    // The optimal point when A is well conditioned; otherwise the best of the ends and the midpoint.
    // A is symmetric positive semi-definite: its eigenvalues are its singular values.
    const Eigen::Vector3d spectrum =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A, Eigen::EigenvaluesOnly).eigenvalues();
    const double smallest = std::max(0.0, spectrum(0)), largest = spectrum(2);
    bool placed = false;
    if (largest > 0 && smallest > 1e-8 * largest) {
      Eigen::Vector3d p = -A.ldlt().solve(b);
      const Eigen::Vector3d mid = 0.5 * (point(u) + point(v));
      // Keep the optimum close to the edge, so that the shape stays local.
      if ((p - mid).norm() <= 2.0 * (point(u) - point(v)).norm()) {
        c.position = p;
        c.cost = cost_at(q, p);
        placed = true;
      }
    }
    if (!placed) {
      c.cost = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& p : {point(u), point(v), Eigen::Vector3d(0.5 * (point(u) + point(v)))}) {
        const double cost = cost_at(q, p);
        if (cost < c.cost) {
          c.cost = cost;
          c.position = p;
        }
      }
    }
    heap_.push(c);
  }

  std::vector<int> alive_faces(int v) const {
    std::vector<int> result;
    for (int f : vertex_faces_[v])
      if (face_alive_[f]) result.push_back(f);
    return result;
  }

  std::vector<int> neighbours(int v) const {
    std::vector<int> result;
    for (int f : vertex_faces_[v]) {
      if (!face_alive_[f]) continue;
      for (int k = 0; k < 3; ++k)
        if (faces_(f, k) != v) result.push_back(faces_(f, k));
    }
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
  }

  static bool contains(const Eigen::Matrix<int, 1, 3>& face, int v) {
    return face(0) == v || face(1) == v || face(2) == v;
  }

  bool can_collapse(int u, int v, const Eigen::Vector3d& p) const {
    // Link condition: the common neighbours of u and v are exactly the two
    // vertices opposite the edge.
    const auto nu = neighbours(u), nv = neighbours(v);
    std::vector<int> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    int shared_faces = 0;
    for (int f : alive_faces(u))
      if (contains(faces_.row(f), v)) ++shared_faces;
    if (shared_faces != 2 || common.size() != 2) return false;
    if (alive_vertices_ <= 4) return false;
    // No fold-over and no degenerate face among the faces that move.
    for (int w : {u, v})
      for (int f : alive_faces(w)) {
        const auto face = faces_.row(f);
        if (contains(face, u) && contains(face, v)) continue;
        Eigen::Vector3d corner[3], moved[3];
        for (int k = 0; k < 3; ++k) {
          corner[k] = point(face(k));
          moved[k] = face(k) == w ? p : corner[k];
        }
        const Eigen::Vector3d before = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
        const Eigen::Vector3d after = (moved[1] - moved[0]).cross(moved[2] - moved[0]);
        const double longest = std::max({(moved[1] - moved[0]).squaredNorm(), (moved[2] - moved[1]).squaredNorm(),
                                         (moved[0] - moved[2]).squaredNorm()});
        if (after.norm() <= 1e-6 * longest) return false;  // (near-)degenerate: sliver angles below ~1e-4 degrees
        if (before.normalized().dot(after.normalized()) < min_cos_) return false;
      }
    return true;
  }

  void collapse(int u, int v, const Eigen::Vector3d& p) {
    positions_.row(u) = p.transpose();
    quadric_[u] += quadric_[v];
    for (int f : vertex_faces_[v]) {
      if (!face_alive_[f]) continue;
      if (contains(faces_.row(f), u)) {
        face_alive_[f] = 0;
        continue;
      }
      for (int k = 0; k < 3; ++k)
        if (faces_(f, k) == v) faces_(f, k) = u;
      vertex_faces_[u].push_back(f);
    }
    vertex_faces_[u] = alive_faces(u);
    vertex_faces_[v].clear();
    vertex_alive_[v] = 0;
    merged_into_[v] = u;
    --alive_vertices_;
    // Only the edges at u change cost; the others are re-checked for validity when popped.
    ++stamp_[u];
    for (int w : neighbours(u)) push(u, w);
  }

  SimplifyOptions options_;
  double min_cos_;
  // Positions are kept relative to working_origin: a quadric's plane offsets
  // grow with the distance from the origin and its errors are differences of
  // their squares (spot 5·10^6 units away had every cost rounded to 0).
  Eigen::RowVector3d origin_;
  mesh::Vertices positions_;
  mesh::Faces faces_;
  std::vector<char> face_alive_, vertex_alive_;
  std::vector<int> stamp_;
  std::vector<std::vector<int>> vertex_faces_;
  std::vector<Quadric, Eigen::aligned_allocator<Quadric>> quadric_;
  std::vector<int> merged_into_;
  int alive_vertices_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> heap_;
};

}  // namespace

SimplifyResult simplify_qslim(const mesh::TriMesh& mesh, const SimplifyOptions& options) {
  if (!mesh.is_closed()) throw InputError("simplification needs a closed surface");
  if (options.target_vertices < 4) throw UsageError("the target vertex count must be at least 4");
  SimplifyResult result;
  Collapser collapser(mesh, options);
  collapser.run(result);
  collapser.extract(result);
  return result;
}

std::vector<double> transfer_mass(const std::vector<double>& fine_mass, const std::vector<int>& fine_to_coarse,
                                  int coarse_vertices) {
  std::vector<double> coarse(coarse_vertices, 0.0);
  for (std::size_t v = 0; v < fine_mass.size(); ++v) coarse[fine_to_coarse[v]] += fine_mass[v];
  return coarse;
}

}  // namespace ssq::simplify
