#pragma once
// The centre of the largest disc inside an intersection of half-planes: the
// point that maximises the smallest signed distance to their lines. This is
// where optimisation-based untangling places a vertex (Freitag and Plassmann
// 2000): seen from a vertex, each element around it keeps its orientation on
// one side of a line, so the positions where all of them do form a convex
// polygon, and its incentre is the position furthest from inverting any of
// them. Where the polygon is empty, the same point leaves the most inverted
// element least inverted.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace ssq::util {

// A half-plane n·u + c ≥ 0 with |n| = 1: n·u + c is u's signed distance to its line.
struct HalfPlane {
  Eigen::Vector2d normal;
  double offset = 0;
};

// The half-plane a·u + b ≥ 0, scaled so that a has unit length; none when a = 0.
std::optional<HalfPlane> half_plane(const Eigen::Vector2d& a, double b);

struct InscribedDisc {
  Eigen::Vector2d centre;
  double radius = 0;  // the smallest signed distance: negative when the half-planes share no point
};

// Maximises min_k (n_k·u + c_k) over u, a linear program in (u, r) solved
// exactly at the vertices of its arrangement (cubic in the number of
// half-planes: meant for the dozen or so around one vertex).
// None when the maximum is unbounded (the normals all lie in an open
// half-plane: some direction moves away from every line), when all the lines
// are parallel, or when there are fewer than three.
std::optional<InscribedDisc> largest_inscribed_disc(const std::vector<HalfPlane>& planes);

}  // namespace ssq::util
