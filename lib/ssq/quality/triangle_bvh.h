#pragma once
// Closest points on a triangle set: a bounding-volume hierarchy (median
// splits, axis-aligned boxes) with the exact point–triangle distance of
// Ericson, "Real-Time Collision Detection" (2005), §5.1.5.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::quality {

using Triangle = std::array<int, 3>;

struct ClosestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  // Weights of the triangle's corners (a, b, c) giving `point`; they sum to 1.
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
  int triangle = -1;  // index into the triangle list given to the hierarchy
  double squared_distance = std::numeric_limits<double>::infinity();
};

// The point of triangle abc nearest p (Ericson's Voronoi-region tests). A
// degenerate (collinear) triangle is treated as its three edges.
ClosestPoint closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

class TriangleBvh {
 public:
  // \pre every index of `triangles` is a row of `positions`; at least one triangle.
  // \throw std::invalid_argument otherwise.
  TriangleBvh(const mesh::Vertices& positions, const std::vector<Triangle>& triangles);

  // The nearest point of all triangles to p. Among triangles at exactly the
  // same distance the result depends only on the hierarchy, so it is the
  // same on every run.
  ClosestPoint closest_point(const Eigen::Vector3d& p) const;

  int num_triangles() const { return static_cast<int>(order_.size()); }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0;  // leaf: first slot in order_; internal: index of the left child (right = first + 1)
    int count = 0;  // leaf: number of triangles; 0 for an internal node
  };
  void build(int node, int begin, int end, std::vector<Eigen::Vector3d>& centroids);

  std::vector<Node> nodes_;
  std::vector<int> order_;  // triangle ids in leaf order
  // Corner positions in leaf order, so that a leaf's triangles are contiguous in memory.
  std::vector<Eigen::Vector3d> a_, b_, c_;
  // Each triangle's bounding box, in leaf order: a leaf's triangles that
  // cannot be nearer than the best so far are skipped without the exact test.
  std::vector<Eigen::Vector3d> box_lo_, box_hi_;
};

}  // namespace ssq::quality
