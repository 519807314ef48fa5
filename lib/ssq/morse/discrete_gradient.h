#pragma once
// A discrete gradient (Forman) of a per-vertex scalar field on a closed
// triangle mesh: an acyclic matching of vertices with edges and of edges with
// triangles. Unmatched cells are critical: vertices are minima, edges are
// saddles, triangles are maxima. It is the combinatorial backbone of the
// Morse–Smale complex (§4.1): its V-paths (descending along mesh edges,
// ascending across triangles) never cross, so the complex they span is valid
// for any input, however degenerate.
//
// Construction (Robins, Wood, Sheppard 2011, "Theory and algorithms for
// constructing discrete Morse complexes from grayscale digital images"):
// vertices are totally ordered by (f, index), simulation of simplicity, and
// each vertex's lower star is matched on its own. A vertex whose lower link
// is empty is a minimum; one whose lower link is the whole cycle is a maximum
// and owns one critical triangle; a vertex whose lower link has k ≥ 2 chains
// is a (k−1)-fold saddle and owns k−1 critical edges, i.e. multi-saddles come
// out split into simple saddles. The vertex is matched with its steepest lower
// edge, every other chain keeps its steepest edge critical.
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::morse {

// Simulation of simplicity: a < b iff (f[a], a) < (f[b], b).
inline bool lower(const std::vector<double>& f, int a, int b) { return f[a] < f[b] || (f[a] == f[b] && a < b); }

class DiscreteGradient {
 public:
  // \pre mesh closed, f.size() == mesh.num_vertices(), every value finite.
  DiscreteGradient(const mesh::TriMesh& mesh, const std::vector<double>& f);

  const mesh::TriMesh& mesh() const { return *mesh_; }
  const std::vector<double>& values() const { return *f_; }

  int vertex_edge(int v) const { return vertex_edge_[v]; }  // edge matched with v, -1 if v is critical
  int edge_vertex(int e) const { return edge_vertex_[e]; }  // vertex matched with e, or -1
  int edge_face(int e) const { return edge_face_[e]; }      // triangle matched with e, or -1
  int face_edge(int f) const { return face_edge_[f]; }      // edge matched with f, -1 if f is critical
  bool is_critical_vertex(int v) const { return vertex_edge_[v] < 0; }
  bool is_critical_edge(int e) const { return edge_vertex_[e] < 0 && edge_face_[e] < 0; }
  bool is_critical_face(int f) const { return face_edge_[f] < 0; }

  // One step of a descending V-path: the other end of the edge matched with v (-1 if v is critical).
  int descend(int v) const;
  // One step of an ascending dual V-path: the triangle across the edge matched with f (-1 if critical).
  int ascend(int f) const;
  // The halfedge of edge e that lies in face f. \pre e is an edge of f.
  int halfedge_in_face(int e, int f) const;
  // The critical vertex / triangle where the V-path from v / f ends.
  int minimum_of(int v) const;
  int maximum_of(int f) const;

  // Cancellation (Forman 1998, Thm 11.1): the saddle edge e and the critical
  // vertex m (triangle t) must be joined by exactly one V-path; it is reversed
  // so that both become regular. \throw std::logic_error when not so joined.
  void cancel_minimum(int e, int m);
  void cancel_maximum(int e, int t);
  // Anti-cancellation: unmatches v from its edge, creating a new minimum (v) and
  // a new saddle (that edge). Returns the edge. \pre v is not critical.
  int split_vertex(int v);
  // Anti-cancellation: unmatches triangle f from its edge, creating a new
  // maximum (f) and a new saddle (that edge). Returns the edge. \pre f is not critical.
  int split_face(int f);

 private:
  void match_lower_star(int v);
  void match(int v, int e) { vertex_edge_[v] = e; edge_vertex_[e] = v; }
  void match_face(int e, int f) { edge_face_[e] = f; face_edge_[f] = e; }

  const mesh::TriMesh* mesh_;
  const std::vector<double>* f_;
  std::vector<int> vertex_edge_, edge_vertex_, edge_face_, face_edge_;
};

}  // namespace ssq::morse
