#pragma once
// Deterministic, area-uniform point samples of a triangulated surface, the
// sampling side of a Metro-style distance (Cignoni, Rocchini, Scopigno 1998).
#include <Eigen/Core>
#include <vector>

#include "ssq/quality/triangle_bvh.h"

namespace ssq::quality {

struct FaceSample {
  Eigen::Vector3d point;
  int triangle;
};

// `count` points spread over the triangles in proportion to area: triangle t
// (in list order, cumulative area C_t of A) receives
//   round(count · C_t / A) − round(count · C_{t−1} / A)
// points, so the total is exactly `count`, and they are the first points of
// the R2 low-discrepancy sequence (u, v) = frac(1/3 + k·(α₁, α₂)),
// α = (0.7548776662466927, 0.5698402909980532), folded into the triangle
// ((u, v) → (1 − u, 1 − v) when u + v > 1) and placed at a + u(b − a) + v(c − a).
// The first point of every triangle is its centroid. Each sample stands for
// area A / count. No randomness: the same input gives the same samples.
// \pre count ≥ 0; indices are rows of `positions`.
std::vector<FaceSample> sample_triangles(const mesh::Vertices& positions, const std::vector<Triangle>& triangles,
                                         long count);

// Sum of the triangle areas.
double total_area(const mesh::Vertices& positions, const std::vector<Triangle>& triangles);

}  // namespace ssq::quality
