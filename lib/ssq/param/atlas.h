#pragma once
// The atlas of charts of a quadrangular complex over a triangle mesh (§5.1).
//
// Every patch P_α is charted onto the unit square, corner k of the patch at
// square_corner(k) (corner 0 is the origin), counter-clockwise, so the chart
// is right-handed with the outward normal. Gluing two patches along a side
// gives the transition side_transition() of Eq. 5; the sides are known from
// the corner numbering alone.
//
// On the mesh, the transitions are carried as a discrete connection: every
// face has a frame (the chart of the patch it was cut from), every face
// corner at a regular (non-node) vertex stores the transition from that
// vertex's own chart to the face frame (its gauge), and every corner at a
// node vertex stores the node's corner point in the face frame. The
// transition between two adjacent vertices, Eq. 6's φ_βα, is read off a face
// they share. This is flat around every regular vertex and has the holonomy
// of the node's valence around a node, which is exactly the path dependence
// the paper mentions: composing through the faces of one vertex fan is the
// "shorter way round".
//
// Merged arcs (several arcs along the same mesh edges) are ordered
// laterally from where they diverge (or from the cyclic order of the
// patches at their common node), so crossing a merged edge composes the
// transitions of every degenerate patch in between.
//
// Swapping a vertex into another chart (§5.2.1) is a change of gauge at that
// vertex; relocating a node (§5.2.2) re-gauges one vertex fan.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/param/transition.h"

namespace ssq::param {

// One side of a patch and how it is glued.
struct PatchSide {
  int neighbour = -1;       // patch across this side
  int neighbour_side = -1;  // its side glued to this one
  bool forward = true;      // the side runs along its arc's path (nodes[0] → nodes[1])
  Transition to_this;       // neighbour's chart → this patch's chart
};

class Atlas {
 public:
  // \pre mesh closed; complex validated against it (complex::validate_complex).
  // \throw InputError "<source>: ..." when arcs and patches do not fit together
  //        (an arc used by other than two patch sides, a face in no patch, two
  //        patches touching without being glued). Vertices around which the
  //        charts do not close are counted (chart_defects()), not refused.
  // `warn`: say on stderr when the arcs cannot cut the faces or the charts do not close.
  Atlas(const mesh::TriMesh& mesh, const complex::Complex& complex, const std::string& source = "complex",
        bool warn = true);

  const mesh::TriMesh& mesh() const { return *mesh_; }
  // Combinatorics of the complex; node vertices follow relocations. Arc paths
  // are those of the input (see trace_arcs() in relax.h for the relaxed ones).
  const complex::Complex& complex() const { return complex_; }
  int num_patches() const { return static_cast<int>(complex_.patches.size()); }
  const PatchSide& side(int patch, int k) const { return sides_[4 * patch + k]; }
  // Regular vertices around which the charts do not close (the complex's arcs
  // and patches disagree there); 0 for a consistent complex.
  int chart_defects() const { return defects_; }

  bool is_node_vertex(int v) const { return vertex_patch_[v] < 0; }
  int vertex_patch(int v) const { return vertex_patch_[v]; }
  const std::vector<int>& vertex_patches() const { return vertex_patch_; }
  const Eigen::Vector2d& uv(int v) const { return uv_[v]; }
  void set_uv(int v, const Eigen::Vector2d& uv) { uv_[v] = uv; }

  // For h = i→j with i, j regular: the transition from j's chart to i's chart.
  Transition transition(int h) const;
  // For h = i→j with i regular and j a node vertex: the node's point in i's chart.
  Eigen::Vector2d node_point(int h) const;
  // The complex node at the corner of face corner c (c = 3f+k) at a node vertex.
  int corner_node(int c) const { return corner_node_[c]; }

  int face_frame(int f) const { return face_patch_[f]; }
  // The corners of face f in its frame (chart face_frame(f)).
  std::array<Eigen::Vector2d, 3> face_uv(int f) const;
  // The same face in the chart of the vertex at corner k (which must be regular).
  std::array<Eigen::Vector2d, 3> face_uv_in_vertex_chart(int f, int k) const;

  // §5.2.1: moves every regular vertex whose coordinates leave the unit square
  // into a chart where they fall inside (the chart of a neighbour, of an
  // incident face, or of a degenerate patch between merged arcs on an incident
  // edge), until none is left. Returns the number of swaps.
  int swap_out_of_range();
  // Around a node of valence k ≠ 4 the charts overlap (going round it adds
  // (k − 4)·π/2), so a vertex near the node can be in range in two charts of
  // which only one is its sector. Re-grows every patch breadth first from
  // its vertices deep inside the square, through vertices in range in it; a
  // vertex goes to the first patch that reaches it. Returns the number of
  // vertices that changed chart.
  int regrow_patches();
  // Candidate charts of regular vertex v: (patch, change of chart from v's chart).
  std::vector<std::pair<int, Transition>> candidate_charts(int v) const;

  // Moves the node at vertex `from` to the adjacent regular vertex `to`
  // (§5.2.2). Refused (returns false) when `from` hosts several nodes, `to` is
  // not an adjacent regular vertex, or another node vertex is adjacent to `from`.
  bool move_node(int from, int to);
  // The node's corner point in the chart of regular vertex v, for v adjacent to node vertex n.
  Eigen::Vector2d node_point_from(int v, int n) const;

 private:
  void reset_vertex_data();
  void build_from_arcs(const std::string& source);
  void build_from_ownership(const std::string& source);
  int build_gauges();  // returns the vertices around which the charts do not close
  void change_chart(int v, int patch, const Transition& S);

  const mesh::TriMesh* mesh_;
  complex::Complex complex_;
  std::vector<PatchSide> sides_;
  std::vector<int> face_patch_;
  std::vector<Transition> edge_transition_;  // per half-edge x: face(twin x) frame → face(x) frame
  // Per canonical edge: the degenerate patches between merged arcs, each with
  // the transition from the frame of the face right of the canonical half-edge.
  std::vector<std::vector<std::pair<int, Transition>>> merged_chain_;
  std::vector<Transition> gauge_;          // per corner at a regular vertex: vertex chart → face frame
  std::vector<Eigen::Vector2d> corner_point_;  // per corner at a node vertex: node point in face frame
  std::vector<int> corner_node_;
  std::vector<int> vertex_patch_;
  std::vector<Eigen::Vector2d> uv_;
  int defects_ = 0;
  int corner_defects_ = 0;  // node corners whose patch has no corner at that node
};

// The derivative of face f's chart map (surface → its frame), in an
// orthonormal frame of the face's plane, and the face's surface area; no
// derivative for a degenerate surface triangle.
struct ChartJacobian {
  std::optional<Eigen::Matrix2d> J;
  double area = 0;
};
ChartJacobian chart_jacobian(const Atlas& atlas, int f);

}  // namespace ssq::param
