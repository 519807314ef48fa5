#include "ssq/quality/triangle_bvh.h"

#include <algorithm>
#include <stdexcept>

namespace ssq::quality {
namespace {

constexpr int kLeafSize = 4;

ClosestPoint on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  double t = length2 > 0 ? (p - a).dot(ab) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  ClosestPoint result;
  result.point = a + t * ab;
  result.barycentric = Eigen::Vector3d(1 - t, t, 0);
  result.squared_distance = (p - result.point).squaredNorm();
  return result;
}

double squared_distance_to_box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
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
  ClosestPoint r;
  auto finish = [&](const Eigen::Vector3d& q, double wa, double wb, double wc) {
    r.point = q;
    r.barycentric = Eigen::Vector3d(wa, wb, wc);
    r.squared_distance = (p - q).squaredNorm();
    return r;
  };
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return finish(a, 1, 0, 0);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return finish(b, 0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return finish(a + v * ab, 1 - v, v, 0);
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return finish(c, 0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return finish(a + w * ac, 1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return finish(b + w * (c - b), 0, 1 - w, w);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // collinear corners: the nearest of the three edges
    ClosestPoint best = on_segment(p, a, b);
    ClosestPoint bc = on_segment(p, b, c), ca = on_segment(p, c, a);
    bc.barycentric = Eigen::Vector3d(0, bc.barycentric[0], bc.barycentric[1]);
    ca.barycentric = Eigen::Vector3d(ca.barycentric[1], 0, ca.barycentric[0]);
    if (bc.squared_distance < best.squared_distance) best = bc;
    if (ca.squared_distance < best.squared_distance) best = ca;
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  return finish(a + v * ab + w * ac, 1 - v - w, v, w);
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

ClosestPoint TriangleBvh::closest_point(const Eigen::Vector3d& p) const {
  ClosestPoint best;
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
        ClosestPoint candidate = closest_point_on_triangle(p, a_[i], b_[i], c_[i]);
        if (candidate.squared_distance < best.squared_distance) {
          candidate.triangle = order_[i];
          best = candidate;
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
  return best;
}

}  // namespace ssq::quality
