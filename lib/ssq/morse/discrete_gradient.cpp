#include "ssq/morse/discrete_gradient.h"

#include <cmath>
#include <stdexcept>

namespace ssq::morse {

DiscreteGradient::DiscreteGradient(const mesh::TriMesh& mesh, const std::vector<double>& f)
    : mesh_(&mesh),
      f_(&f),
      vertex_edge_(mesh.num_vertices(), -1),
      edge_vertex_(mesh.num_edges(), -1),
      edge_face_(mesh.num_edges(), -1),
      face_edge_(mesh.num_faces(), -1) {
  for (int v = 0; v < mesh.num_vertices(); ++v) match_lower_star(v);
}

void DiscreteGradient::match_lower_star(int v) {
  const mesh::TriMesh& m = *mesh_;
  const std::vector<double>& f = *f_;
  const mesh::HalfedgeFan hs = m.outgoing_halfedges(v);  // edge i = hs[i]; triangle i = face(hs[i]) spans edges i, i+1
  const int n = static_cast<int>(hs.size());
  std::vector<char> is_lower(n);
  int lower_count = 0;
  for (int i = 0; i < n; ++i) lower_count += is_lower[i] = lower(f, m.head(hs[i]), v);
  if (lower_count == 0) return;  // minimum: v stays critical

  // Steepest lower edge by slope, ties by the lower neighbour.
  auto steepness = [&](int i) {
    const int u = m.head(hs[i]);
    const double length = std::max((m.position(v) - m.position(u)).norm(), 1e-300);
    return (f[v] - f[u]) / length;
  };
  auto steeper = [&](int i, int j) {
    const double si = steepness(i), sj = steepness(j);
    if (si != sj) return si > sj;
    return lower(f, m.head(hs[i]), m.head(hs[j]));
  };
  auto edge = [&](int i) { return m.edge(hs[((i % n) + n) % n]); };
  auto tri = [&](int i) { return m.face(hs[((i % n) + n) % n]); };

  if (lower_count == n) {
    // Maximum: match v with its steepest edge, then grow two fronts around the
    // link, always taking the lower next edge; the triangle where they meet
    // (next to the highest link vertex) stays critical.
    int p = 0;
    for (int i = 1; i < n; ++i)
      if (steeper(i, p)) p = i;
    match(v, edge(p));
    int ccw = p, cw = p;  // last matched edge on each side
    for (int step = 0; step < n - 1; ++step) {
      const int ua = m.head(hs[(ccw + 1) % n]), ub = m.head(hs[((cw - 1) % n + n) % n]);
      if (lower(f, ua, ub) || (ccw + 1) % n == ((cw - 1) % n + n) % n) {
        match_face(edge(ccw + 1), tri(ccw));
        ++ccw;
      } else {
        match_face(edge(cw - 1), tri(cw - 1));
        --cw;
      }
    }
    return;
  }

  // Regular vertex or saddle: the lower link is a set of chains. Find chain starts.
  int start = 0;
  while (is_lower[start] || !is_lower[(start + 1) % n]) start = (start + 1) % n;  // start = a non-lower index before a chain
  std::vector<std::pair<int, int>> chains;  // [first, last] indices, last may exceed n (cyclic)
  for (int k = 1; k <= n; ++k) {
    const int i = start + k;
    if (is_lower[i % n] && !is_lower[(i - 1) % n]) {
      int j = i;
      while (is_lower[(j + 1) % n]) ++j;
      chains.push_back({i, j});
    }
  }
  int p = -1;  // steepest edge overall, matched with v
  for (int i = 0; i < n; ++i)
    if (is_lower[i] && (p < 0 || steeper(i, p))) p = i;
  for (auto [first, last] : chains) {
    int root = -1;
    for (int i = first; i <= last; ++i)
      if (i % n == p) root = i;
    if (root < 0) {
      root = first;
      for (int i = first + 1; i <= last; ++i)
        if (steeper(i % n, root % n)) root = i;
    } else {
      match(v, edge(root));
    }
    // Every other edge of the chain is matched with the triangle towards the root.
    for (int i = root + 1; i <= last; ++i) match_face(edge(i), tri(i - 1));
    for (int i = root - 1; i >= first; --i) match_face(edge(i), tri(i));
  }
}

int DiscreteGradient::descend(int v) const {
  const int e = vertex_edge_[v];
  if (e < 0) return -1;
  const int h = mesh_->edge_halfedge(e);
  return mesh_->tail(h) == v ? mesh_->head(h) : mesh_->tail(h);
}

int DiscreteGradient::halfedge_in_face(int e, int f) const {
  const int h = mesh_->edge_halfedge(e);
  return mesh::TriMesh::face(h) == f ? h : mesh_->twin(h);
}

int DiscreteGradient::ascend(int f) const {
  const int e = face_edge_[f];
  if (e < 0) return -1;
  return mesh::TriMesh::face(mesh_->twin(halfedge_in_face(e, f)));
}

int DiscreteGradient::minimum_of(int v) const {
  for (int next; (next = descend(v)) >= 0;) v = next;
  return v;
}

int DiscreteGradient::maximum_of(int f) const {
  for (int next; (next = ascend(f)) >= 0;) f = next;
  return f;
}

void DiscreteGradient::cancel_minimum(int e, int target) {
  if (!is_critical_edge(e) || !is_critical_vertex(target)) throw std::logic_error("cancel_minimum: cells are not critical");
  const int h = mesh_->edge_halfedge(e);
  const int a = mesh_->tail(h), b = mesh_->head(h);
  const bool via_a = minimum_of(a) == target, via_b = minimum_of(b) == target;
  if (via_a == via_b) throw std::logic_error("cancel_minimum: saddle and minimum are not joined by exactly one V-path");
  int x = via_a ? a : b;
  int incoming = e;
  while (true) {
    const int outgoing = vertex_edge_[x];
    match(x, incoming);
    if (outgoing < 0) break;  // x was the target minimum
    const int hh = mesh_->edge_halfedge(outgoing);
    x = mesh_->tail(hh) == x ? mesh_->head(hh) : mesh_->tail(hh);
    incoming = outgoing;
  }
}

void DiscreteGradient::cancel_maximum(int e, int target) {
  if (!is_critical_edge(e) || !is_critical_face(target)) throw std::logic_error("cancel_maximum: cells are not critical");
  const int h = mesh_->edge_halfedge(e);
  const int fa = mesh::TriMesh::face(h), fb = mesh::TriMesh::face(mesh_->twin(h));
  const bool via_a = maximum_of(fa) == target, via_b = maximum_of(fb) == target;
  if (via_a == via_b) throw std::logic_error("cancel_maximum: saddle and maximum are not joined by exactly one V-path");
  int t = via_a ? fa : fb;
  int incoming = e;
  while (true) {
    const int outgoing = face_edge_[t];
    const int next = outgoing < 0 ? -1 : ascend(t);
    match_face(incoming, t);
    if (outgoing < 0) break;
    t = next;
    incoming = outgoing;
  }
}

int DiscreteGradient::split_vertex(int v) {
  const int e = vertex_edge_[v];
  if (e < 0) throw std::logic_error("split_vertex: vertex is critical");
  vertex_edge_[v] = -1;
  edge_vertex_[e] = -1;
  return e;
}

int DiscreteGradient::split_face(int f) {
  const int e = face_edge_[f];
  if (e < 0) throw std::logic_error("split_face: triangle is critical");
  face_edge_[f] = -1;
  edge_face_[e] = -1;
  return e;
}

}  // namespace ssq::morse
