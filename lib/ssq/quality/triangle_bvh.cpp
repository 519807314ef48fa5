#include "ssq/quality/triangle_bvh.h"

#include <algorithm>
#include <stdexcept>

namespace ssq::quality {
namespace {

constexpr int kLeafSize = 4;

// A closest point in plain doubles. Queries are written in scalar arithmetic
// on the coordinates, in the order Eigen's expressions evaluate (the same
// bits): they are the innermost loop of every distance, projection and
// fairing move, and the sanitized build, which does not inline Eigen's small
// expressions, ran them four times slower as Eigen code. Only the winner of a
// query becomes a ClosestPoint.
struct Nearest {
  double point[3], weight[3];  // weights of the corners (a, b, c)
  double squared_distance;
};

inline double dot(const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; }

// q with corner weights (u, v, w), at its distance from p.
inline Nearest at(const double* p, const double* q, double u, double v, double w) {
  const double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  return {{q[0], q[1], q[2]}, {u, v, w}, dot(d, d)};
}

// The point nearest p on the side from corner i to corner j of the triangle
// whose corners are `corner`: weights 1 − t and t there, 0 at the third.
Nearest nearest_on_side(const double* p, const double* const corner[3], int i, int j) {
  const double *a = corner[i], *b = corner[j];
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double length2 = dot(ab, ab);
  const double t = std::clamp(length2 > 0 ? dot(ap, ab) / length2 : 0.0, 0.0, 1.0);
  const double q[3] = {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]};
  Nearest n = at(p, q, 0, 0, 0);
  n.weight[i] = 1 - t;
  n.weight[j] = t;
  return n;
}

// Ericson's Voronoi-region tests.
Nearest nearest_on_triangle(const double* p, const double* a, const double* b, const double* c) {
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return at(p, a, 1, 0, 0);
  const double bp[3] = {p[0] - b[0], p[1] - b[1], p[2] - b[2]};
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return at(p, b, 0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    const double q[3] = {a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]};
    return at(p, q, 1 - v, v, 0);
  }
  const double cp[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return at(p, c, 0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    const double q[3] = {a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]};
    return at(p, q, 1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    const double q[3] = {b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])};
    return at(p, q, 0, 1 - w, w);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // collinear corners: the nearest of the three edges
    const double* const corner[3] = {a, b, c};
    Nearest best = nearest_on_side(p, corner, 0, 1);
    const Nearest bc = nearest_on_side(p, corner, 1, 2), ca = nearest_on_side(p, corner, 2, 0);
    if (bc.squared_distance < best.squared_distance) best = bc;
    if (ca.squared_distance < best.squared_distance) best = ca;
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  const double q[3] = {a[0] + v * ab[0] + w * ac[0], a[1] + v * ab[1] + w * ac[1], a[2] + v * ab[2] + w * ac[2]};
  return at(p, q, 1 - v - w, v, w);
}

ClosestPoint closest_point_of(const Nearest& n, int triangle) {
  ClosestPoint c;
  c.point = Eigen::Vector3d(n.point[0], n.point[1], n.point[2]);
  c.barycentric = Eigen::Vector3d(n.weight[0], n.weight[1], n.weight[2]);
  c.triangle = triangle;
  c.squared_distance = n.squared_distance;
  return c;
}

inline double squared_distance_to_box(const double* p, const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
  const double *lo = low.data(), *hi = high.data();
  double d2 = 0;
  for (int c = 0; c < 3; ++c) {
    const double below = lo[c] - p[c], above = p[c] - hi[c];
    if (below > 0) d2 += below * below;
    else if (above > 0) d2 += above * above;
  }
  return d2;
}

}  // namespace

ClosestPoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  return closest_point_of(nearest_on_triangle(p.data(), a.data(), b.data(), c.data()), -1);
}

TriangleBvh::TriangleBvh(const mesh::Vertices& positions, const std::vector<Triangle>& triangles) {
  if (triangles.empty()) throw std::invalid_argument("TriangleBvh: no triangles");
  const int n = static_cast<int>(triangles.size());
  std::vector<Eigen::Vector3d> centroids(n);
  a_.resize(n);
  b_.resize(n);
  c_.resize(n);
  for (int t = 0; t < n; ++t) {
    for (int k : triangles[t])
      if (k < 0 || k >= positions.rows()) throw std::invalid_argument("TriangleBvh: vertex index out of range");
    a_[t] = positions.row(triangles[t][0]).transpose();
    b_[t] = positions.row(triangles[t][1]).transpose();
    c_[t] = positions.row(triangles[t][2]).transpose();
    centroids[t] = (a_[t] + b_[t] + c_[t]) / 3.0;
  }
  order_.resize(n);
  for (int t = 0; t < n; ++t) order_[t] = t;
  nodes_.reserve(2 * (n / kLeafSize + 1));
  nodes_.emplace_back();
  build(0, 0, n, centroids);
  // Store the corners in leaf order.
  std::vector<Eigen::Vector3d> a(n), b(n), c(n);
  for (int i = 0; i < n; ++i) {
    a[i] = a_[order_[i]];
    b[i] = b_[order_[i]];
    c[i] = c_[order_[i]];
  }
  a_.swap(a);
  b_.swap(b);
  c_.swap(c);
  box_lo_.resize(n);
  box_hi_.resize(n);
  for (int i = 0; i < n; ++i) {
    box_lo_[i] = a_[i].cwiseMin(b_[i]).cwiseMin(c_[i]);
    box_hi_[i] = a_[i].cwiseMax(b_[i]).cwiseMax(c_[i]);
  }
}

void TriangleBvh::build(int node, int begin, int end, std::vector<Eigen::Vector3d>& centroids) {
  Eigen::Vector3d lo = a_[order_[begin]], hi = lo;
  Eigen::Vector3d centroid_lo = centroids[order_[begin]], centroid_hi = centroid_lo;
  for (int i = begin; i < end; ++i) {
    const int t = order_[i];
    lo = lo.cwiseMin(a_[t]).cwiseMin(b_[t]).cwiseMin(c_[t]);
    hi = hi.cwiseMax(a_[t]).cwiseMax(b_[t]).cwiseMax(c_[t]);
    centroid_lo = centroid_lo.cwiseMin(centroids[t]);
    centroid_hi = centroid_hi.cwiseMax(centroids[t]);
  }
  nodes_[node].lo = lo;
  nodes_[node].hi = hi;
  Eigen::Index axis;
  const double extent = (centroid_hi - centroid_lo).maxCoeff(&axis);
  if (end - begin <= kLeafSize || !(extent > 0)) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  // Median split along the widest spread of centroids; ties broken by index
  // so that the hierarchy does not depend on the sort implementation.
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end, [&](int s, int t) {
    const double cs = centroids[s][axis], ct = centroids[t][axis];
    return cs < ct || (cs == ct && s < t);
  });
  const int left = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build(left, begin, middle, centroids);
  build(left + 1, middle, end, centroids);
}

ClosestPoint TriangleBvh::closest_point(const Eigen::Vector3d& point) const {
  const double* p = point.data();
  Nearest best{{0, 0, 0}, {0, 0, 0}, std::numeric_limits<double>::infinity()};
  int best_slot = -1;
  struct Entry {
    int node;
    double squared_distance;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, squared_distance_to_box(p, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.squared_distance >= best.squared_distance) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        // Only a strictly nearer triangle replaces the best, so this skips no possible winner.
        if (squared_distance_to_box(p, box_lo_[i], box_hi_[i]) >= best.squared_distance) continue;
        const Nearest candidate = nearest_on_triangle(p, a_[i].data(), b_[i].data(), c_[i].data());
        if (candidate.squared_distance < best.squared_distance) {
          best = candidate;
          best_slot = i;
        }
      }
      continue;
    }
    const int left = node.first, right = node.first + 1;
    const double dl = squared_distance_to_box(p, nodes_[left].lo, nodes_[left].hi);
    const double dr = squared_distance_to_box(p, nodes_[right].lo, nodes_[right].hi);
    // Visit the nearer child first (pushed last), so the bound shrinks early.
    if (dl <= dr) {
      stack[top++] = {right, dr};
      stack[top++] = {left, dl};
    } else {
      stack[top++] = {left, dl};
      stack[top++] = {right, dr};
    }
  }
  if (best_slot < 0) return ClosestPoint();
  return closest_point_of(best, order_[best_slot]);
}

}  // namespace ssq::quality
