#pragma once
// The triangle mesh of the suite: plain Eigen arrays plus half-edge adjacency
// built once. Half-edge h = 3*f + k runs from corner k of face f to corner
// (k+1)%3, so face, next and prev are arithmetic and only twins are stored.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ssq::mesh {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

// The outgoing half-edges of one vertex: a view into its mesh, valid while
// the mesh lives and keeps its faces.
class HalfedgeFan {
 public:
  HalfedgeFan(const int* first, const int* last) : first_(first), last_(last) {}
  const int* begin() const { return first_; }
  const int* end() const { return last_; }
  std::size_t size() const { return static_cast<std::size_t>(last_ - first_); }
  bool empty() const { return first_ == last_; }
  int operator[](std::size_t i) const { return first_[i]; }

 private:
  const int* first_;
  const int* last_;
};

class TriMesh {
 public:
  TriMesh() = default;
  // \pre F is edge-manifold, vertex-manifold and consistently oriented, every
  //      vertex is referenced (see prepare_mesh()).
  // \throw InputError naming the first violation otherwise.
  TriMesh(Vertices V, Faces F);

  const Vertices& V() const { return V_; }
  const Faces& F() const { return F_; }
  Eigen::Vector3d position(int v) const { return V_.row(v).transpose(); }
  void set_positions(const Vertices& V);

  int num_vertices() const { return static_cast<int>(V_.rows()); }
  int num_faces() const { return static_cast<int>(F_.rows()); }
  int num_halfedges() const { return 3 * num_faces(); }
  int num_edges() const { return num_edges_; }
  int num_boundary_edges() const { return num_boundary_edges_; }
  bool is_closed() const { return num_boundary_edges_ == 0; }
  int euler_characteristic() const { return num_vertices() - num_edges() + num_faces(); }
  int num_components() const { return num_components_; }
  // Connected component of vertex v, numbered in order of each one's lowest vertex.
  int component(int v) const { return component_[v]; }
  // Genus of the (possibly bounded) surface: (2c − χ − b) / 2.
  int genus() const;

  static int face(int h) { return h / 3; }
  static int next(int h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static int prev(int h) { return h % 3 == 0 ? h + 2 : h - 1; }
  int tail(int h) const { return F_(h / 3, h % 3); }
  int head(int h) const { return F_(h / 3, (h % 3 + 1) % 3); }
  // The vertex opposite half-edge h in its face (where the angle of Eq. 2 sits).
  int opposite(int h) const { return F_(h / 3, (h % 3 + 2) % 3); }
  int twin(int h) const { return twin_[h]; }  // -1 on the boundary
  bool is_boundary_halfedge(int h) const { return twin_[h] < 0; }
  // Canonical undirected edge id of h, in [0, num_edges()).
  int edge(int h) const { return edge_of_halfedge_[h]; }
  int edge_halfedge(int e) const { return halfedge_of_edge_[e]; }

  // An outgoing half-edge of v; for a boundary vertex, the one on the boundary,
  // so that rotating counter-clockwise visits the whole fan.
  int outgoing(int v) const { return outgoing_[v]; }
  // Next outgoing half-edge around tail(h) counter-clockwise; -1 past the boundary.
  int rotate_ccw(int h) const { return twin_[prev(h)]; }
  bool is_boundary_vertex(int v) const { return is_boundary_vertex_[v]; }
  // Outgoing half-edges of v in counter-clockwise order.
  HalfedgeFan outgoing_halfedges(int v) const {
    return {fan_halfedges_.data() + fan_offset_[v], fan_halfedges_.data() + fan_offset_[v + 1]};
  }
  // Neighbours of v in counter-clockwise order (the one-ring).
  std::vector<int> one_ring(int v) const;
  // The half-edge from → to, -1 when they are not adjacent.
  int halfedge(int from, int to) const;
  // Interior angle of face(h) at tail(h), in radians (stored whenever the positions are set:
  // the Morse-Smale tracing asks for every corner of the mesh at each build).
  double corner_angle(int h) const { return corner_angle_[h]; }
  int valence(int v) const { return valence_[v]; }

  // Boundary loops as vertex sequences, each following the boundary half-edges.
  const std::vector<std::vector<int>>& boundary_loops() const { return boundary_loops_; }

  Eigen::Vector3d face_normal(int f) const;  // unit; zero for a degenerate face
  double face_area(int f) const;
  double surface_area() const;
  double bounding_box_diagonal() const;
  double mean_edge_length() const;

 private:
  void build_adjacency();
  void compute_corner_angles();

  Vertices V_;
  Faces F_;
  std::vector<int> twin_;
  std::vector<int> edge_of_halfedge_;
  std::vector<int> halfedge_of_edge_;
  std::vector<int> outgoing_;
  std::vector<int> valence_;
  std::vector<double> corner_angle_;  // per half-edge
  std::vector<int> fan_offset_, fan_halfedges_;  // vertex v's fan: fan_halfedges_[fan_offset_[v] .. fan_offset_[v+1])
  std::vector<char> is_boundary_vertex_;
  std::vector<std::vector<int>> boundary_loops_;
  int num_edges_ = 0;
  int num_boundary_edges_ = 0;
  int num_components_ = 0;
  std::vector<int> component_;
};

}  // namespace ssq::mesh
