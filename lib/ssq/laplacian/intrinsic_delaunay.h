#pragma once
// The intrinsic Delaunay triangulation of a mesh (Bobenko & Springborn 2007;
// Fisher, Springborn, Bobenko, Schröder 2006): the same vertices and the same
// metric, but edges are geodesics of the surface chosen by Lawson flips on
// edge lengths alone, so no vertex moves and the surface does not change.
// Its cotangent weights are non-negative (the sum of the two angles opposite
// each edge is at most π), which gives the Laplacian a maximum principle on
// meshes with obtuse or needle triangles, where the mesh's own cotangent
// weights go negative and eigenfunctions pick up spurious extrema.
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::laplacian {

// Faces of three half-edges, h = 3f + k as in TriMesh (next and prev are
// arithmetic); an edge may join a vertex to itself or two vertices twice,
// since intrinsic edges are geodesics, not segments.
struct IntrinsicTriangulation {
  std::vector<int> tail;       // per half-edge: the vertex it leaves
  std::vector<int> twin;       // per half-edge; -1 on the boundary
  std::vector<double> length;  // per half-edge, equal on both halves of an edge
  int flips = 0;

  int num_halfedges() const { return static_cast<int>(tail.size()); }
  int head(int h) const { return tail[mesh::TriMesh::next(h)]; }
};

// The mesh's own triangulation, with its edge lengths.
IntrinsicTriangulation intrinsic_triangulation(const mesh::TriMesh& mesh);

// Flips every interior edge whose opposite angles sum to more than π (beyond
// a 1e-10 tolerance on their cotangents) until none is left. An edge is kept
// when flipping it would rewrite a face adjacent to itself (a vertex of
// degree 2 or less inside the pair); no prepared mesh has one to begin with.
// Deterministic; boundary edges are never flipped.
IntrinsicTriangulation intrinsic_delaunay(const mesh::TriMesh& mesh);

// Cotangent of the angle opposite half-edge h, from the edge lengths of its
// face (clamped by laplacian::clamped_cotangent, as the mesh's own are).
double cotangent_opposite(const IntrinsicTriangulation& t, int h);

}  // namespace ssq::laplacian
