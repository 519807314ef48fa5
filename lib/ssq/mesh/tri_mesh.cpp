#include "ssq/mesh/tri_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "ssq/util/errors.h"

namespace ssq::mesh {

TriMesh::TriMesh(Vertices V, Faces F) : V_(std::move(V)), F_(std::move(F)) {
  build_adjacency();
  compute_corner_angles();
}

void TriMesh::set_positions(const Vertices& V) {
  if (V.rows() != V_.rows()) throw InputError("set_positions: vertex count changed");
  V_ = V;
  compute_corner_angles();
}

void TriMesh::compute_corner_angles() {
  corner_angle_.resize(num_halfedges());
  for (int h = 0; h < num_halfedges(); ++h) {
    const Eigen::Vector3d p = position(tail(h));
    const Eigen::Vector3d a = position(head(h)) - p, b = position(opposite(h)) - p;
    corner_angle_[h] = std::atan2(a.cross(b).norm(), a.dot(b));
  }
}

int TriMesh::genus() const {
  return (2 * num_components_ - euler_characteristic() - static_cast<int>(boundary_loops_.size())) / 2;
}

void TriMesh::build_adjacency() {
  const int nv = num_vertices();
  const int nh = num_halfedges();
  for (int f = 0; f < num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F_(f, k) < 0 || F_(f, k) >= nv)
        throw InputError("face " + std::to_string(f) + " references vertex " + std::to_string(F_(f, k)) +
                         " outside [0, " + std::to_string(nv) + ")");

  // Sort half-edges by undirected edge; each group is one edge.
  std::vector<std::tuple<int, int, int>> keyed(nh);
  for (int h = 0; h < nh; ++h) {
    int a = tail(h), b = head(h);
    keyed[h] = {std::min(a, b), std::max(a, b), h};
  }
  std::sort(keyed.begin(), keyed.end());

  twin_.assign(nh, -1);
  edge_of_halfedge_.assign(nh, -1);
  halfedge_of_edge_.clear();
  num_boundary_edges_ = 0;
  for (int i = 0; i < nh;) {
    int j = i;
    while (j < nh && std::get<0>(keyed[j]) == std::get<0>(keyed[i]) &&
           std::get<1>(keyed[j]) == std::get<1>(keyed[i]))
      ++j;
    const int a = std::get<0>(keyed[i]), b = std::get<1>(keyed[i]);
    const std::string name = "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
    if (j - i > 2)
      throw InputError("non-manifold " + name + " is shared by " + std::to_string(j - i) + " faces");
    const int e = static_cast<int>(halfedge_of_edge_.size());
    const int h0 = std::get<2>(keyed[i]);
    halfedge_of_edge_.push_back(h0);
    edge_of_halfedge_[h0] = e;
    if (j - i == 2) {
      const int h1 = std::get<2>(keyed[i + 1]);
      if (tail(h0) == tail(h1))
        throw InputError("inconsistent orientation: faces " + std::to_string(face(h0)) + " and " +
                         std::to_string(face(h1)) + " traverse " + name + " in the same direction");
      twin_[h0] = h1;
      twin_[h1] = h0;
      edge_of_halfedge_[h1] = e;
    } else {
      ++num_boundary_edges_;
    }
    i = j;
  }
  num_edges_ = static_cast<int>(halfedge_of_edge_.size());

  // Fans: every vertex must have its incident faces in a single fan.
  outgoing_.assign(nv, -1);
  is_boundary_vertex_.assign(nv, 0);
  valence_.assign(nv, 0);
  std::vector<int> incident_count(nv, 0);
  for (int h = 0; h < nh; ++h) {
    ++incident_count[tail(h)];
    if (twin_[h] < 0) {
      if (outgoing_[tail(h)] >= 0 && is_boundary_vertex_[tail(h)])
        throw InputError("non-manifold vertex " + std::to_string(tail(h)) +
                         ": its faces form more than one fan (several boundary gaps)");
      outgoing_[tail(h)] = h;
      is_boundary_vertex_[tail(h)] = 1;
    } else if (outgoing_[tail(h)] < 0) {
      outgoing_[tail(h)] = h;
    }
  }
  for (int v = 0; v < nv; ++v) {
    if (outgoing_[v] < 0) throw InputError("vertex " + std::to_string(v) + " is not referenced by any face");
    int count = 0;
    for (int h = outgoing_[v];;) {
      ++count;
      h = rotate_ccw(h);
      if (h < 0 || h == outgoing_[v]) break;
      if (count > incident_count[v]) break;
    }
    if (count != incident_count[v])
      throw InputError("non-manifold vertex " + std::to_string(v) + ": its " + std::to_string(incident_count[v]) +
                       " faces form more than one fan");
    valence_[v] = count + (is_boundary_vertex_[v] ? 1 : 0);
  }
  // The fans, stored once: the Morse-Smale tracing and the relaxation walk them
  // for every vertex many times over.
  fan_offset_.assign(nv + 1, 0);
  fan_halfedges_.clear();
  fan_halfedges_.reserve(nh);
  for (int v = 0; v < nv; ++v) {
    for (int h = outgoing_[v];;) {
      fan_halfedges_.push_back(h);
      h = rotate_ccw(h);
      if (h < 0 || h == outgoing_[v]) break;
    }
    fan_offset_[v + 1] = static_cast<int>(fan_halfedges_.size());
  }

  // Boundary loops: follow boundary half-edges head to head.
  boundary_loops_.clear();
  std::vector<char> seen(nh, 0);
  for (int h = 0; h < nh; ++h) {
    if (twin_[h] >= 0 || seen[h]) continue;
    std::vector<int> loop;
    int g = h;
    while (!seen[g]) {
      seen[g] = 1;
      loop.push_back(tail(g));
      // The next boundary half-edge starts at head(g): the CW-most outgoing one there.
      g = outgoing_[head(g)];
    }
    boundary_loops_.push_back(std::move(loop));
  }

  // Connected components by union-find over edges.
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int h = 0; h < nh; ++h) parent[find(tail(h))] = find(head(h));
  num_components_ = 0;
  component_.assign(nv, -1);
  for (int v = 0; v < nv; ++v) {
    const int root = find(v);
    if (component_[root] < 0) component_[root] = num_components_++;  // v is its component's lowest vertex
    component_[v] = component_[root];
  }
}

std::vector<int> TriMesh::one_ring(int v) const {
  std::vector<int> ring;
  int last = -1;
  for (int h : outgoing_halfedges(v)) {
    ring.push_back(head(h));
    last = h;
  }
  // On the boundary the fan ends with a neighbour reached only through prev().
  if (is_boundary_vertex_[v]) ring.push_back(tail(prev(last)));
  return ring;
}

int TriMesh::halfedge(int from, int to) const {
  for (int h : outgoing_halfedges(from))
    if (head(h) == to) return h;
  return -1;
}

Eigen::Vector3d TriMesh::face_normal(int f) const {
  Eigen::Vector3d a = position(F_(f, 0)), b = position(F_(f, 1)), c = position(F_(f, 2));
  Eigen::Vector3d n = (b - a).cross(c - a);
  double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double TriMesh::face_area(int f) const {
  Eigen::Vector3d a = position(F_(f, 0)), b = position(F_(f, 1)), c = position(F_(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

double TriMesh::surface_area() const {
  double area = 0;
  for (int f = 0; f < num_faces(); ++f) area += face_area(f);
  return area;
}

double TriMesh::bounding_box_diagonal() const {
  if (V_.rows() == 0) return 0;
  return (V_.colwise().maxCoeff() - V_.colwise().minCoeff()).norm();
}

double TriMesh::mean_edge_length() const {
  if (num_edges_ == 0) return 0;
  double sum = 0;
  for (int e = 0; e < num_edges_; ++e) {
    int h = halfedge_of_edge_[e];
    sum += (position(head(h)) - position(tail(h))).norm();
  }
  return sum / num_edges_;
}

}  // namespace ssq::mesh
