#pragma once
// Longest-edge bisection: the surface as it is, cut into better-shaped triangles.
//
// CAD tessellations (a wheel's hub, a joint's shafts) are made of slivers as
// long as the part, a few per flat or cylindrical face. Every stage after
// them suffers: the cotangent Laplacian's eigenfunctions follow the
// tessellation more than the shape, arcs of the Morse–Smale complex can only
// run along those long edges, and the charts fold across them. Splitting
// every edge longer than a length at its midpoint, longest first, leaves the
// piecewise-linear surface point for point where it was (each new vertex lies
// on an old edge), and with it the genus, the components and the
// orientation. Each split halves an edge and joins its midpoint to the
// opposite corners. The edge split is the longest left, so it is the longest
// of both its triangles, and bisection across a triangle's longest edge
// never makes an angle smaller than half the smallest one before (Rosenberg
// and Stenger 1975). Afterwards no edge is longer than the length, and no
// angle is below half the smallest one of the input (flat_delaunay_flips.h
// then raises the small angles where the surface is flat).
#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

struct SplitResult {
  TriMesh mesh;
  int splits = 0;  // edges split (each adds a vertex, and a face per triangle beside the edge)
};

// \pre max_length > 0. Old vertices keep their indices; new ones follow, in
// the order of the splits. Deterministic.
SplitResult split_long_edges(const TriMesh& mesh, double max_length);

// The edge length above which the driver splits: `factor` times the edge of a
// square of the surface's area divided by `target_faces`, the size of the
// quads asked for (factor 2: only triangles longer than two quads are cut).
double long_edge_length(const TriMesh& mesh, long target_faces, double factor = 2.0);

double longest_edge_length(const TriMesh& mesh);

// The share of the surface area in triangles with an edge longer than
// `length`: how much of the surface is tessellated coarser than that.
double long_triangle_area_fraction(const TriMesh& mesh, double length);

// Whether the mesh counts as tessellated coarser than `length`: triangles
// longer than that cover a quarter of the surface or more, as a CAD part's
// slivers do (29 % of the shared universal joint, 81 % of the wheel at
// twice their default quad size), not a fine mesh with a few long triangles
// (a filled hole: 2 % of the closed bunny), where splitting them only
// perturbs what follows.
constexpr double kCoarseTessellation = 0.25;
bool is_coarse_tessellation(const TriMesh& mesh, double length);

}  // namespace ssq::mesh
