#include "ssq/laplacian/intrinsic_delaunay.h"

#include "ssq/laplacian/stiffness.h"

#include <algorithm>
#include <cmath>

namespace ssq::laplacian {

using mesh::TriMesh;

IntrinsicTriangulation intrinsic_triangulation(const TriMesh& mesh) {
  IntrinsicTriangulation t;
  const int n = mesh.num_halfedges();
  t.tail.resize(n);
  t.twin.resize(n);
  t.length.resize(n);
  for (int h = 0; h < n; ++h) {
    t.tail[h] = mesh.tail(h);
    t.twin[h] = mesh.twin(h);
    t.length[h] = (mesh.position(mesh.head(h)) - mesh.position(mesh.tail(h))).norm();
  }
  return t;
}

double cotangent_opposite(const IntrinsicTriangulation& t, int h) {
  // Sides p, q meet at the corner opposite h; c = |h|.
  const double c = t.length[h], p = t.length[TriMesh::next(h)], q = t.length[TriMesh::prev(h)];
  const double cosine = (p * p + q * q - c * c) / 2;  // scaled by p·q, as the sine below
  // Heron's formula in its stable form (sides sorted a ≥ b ≥ e): 4·area².
  double a = c, b = p, e = q;
  if (a < b) std::swap(a, b);
  if (b < e) std::swap(b, e);
  if (a < b) std::swap(a, b);
  const double sixteen_area_sq = (a + (b + e)) * (e - (a - b)) * (e + (a - b)) * (a + (b - e));
  const double sine = 0.5 * std::sqrt(std::max(0.0, sixteen_area_sq));  // 2·area = p·q·sin
  return clamped_cotangent(cosine, sine, p, q);
}

namespace {

bool is_delaunay(const IntrinsicTriangulation& t, int h) {
  return cotangent_opposite(t, h) + cotangent_opposite(t, t.twin[h]) >= -1e-10;
}

// Flips the edge of half-edge a (i → j, in face [i j k]; its twin b in
// [j i l]) to k–l, keeping the two faces' slots: [l k i] and [k l j].
// Returns false, changing nothing, when the two faces share another edge.
bool flip(IntrinsicTriangulation& t, int a) {
  const int b = t.twin[a];
  const int a1 = TriMesh::next(a), a2 = TriMesh::prev(a), b1 = TriMesh::next(b), b2 = TriMesh::prev(b);
  const int fa = TriMesh::face(a), fb = TriMesh::face(b);
  for (int h : {a1, a2, b1, b2}) {
    const int outer = t.twin[h];
    if (outer >= 0 && (TriMesh::face(outer) == fa || TriMesh::face(outer) == fb)) return false;
  }
  const int i = t.tail[a], j = t.tail[b], k = t.tail[a2], l = t.tail[b2];
  const double ij = t.length[a], jk = t.length[a1], ki = t.length[a2], il = t.length[b1], lj = t.length[b2];
  // Unfold the two triangles into the plane across i–j: k above, l below.
  const double xk = (ij * ij + ki * ki - jk * jk) / (2 * ij), yk = std::sqrt(std::max(0.0, ki * ki - xk * xk));
  const double xl = (ij * ij + il * il - lj * lj) / (2 * ij), yl = -std::sqrt(std::max(0.0, il * il - xl * xl));
  const double kl = std::hypot(xk - xl, yk - yl);

  struct Side {
    int twin;
    double length;
  };
  const Side jk_side{t.twin[a1], jk}, ki_side{t.twin[a2], ki}, il_side{t.twin[b1], il}, lj_side{t.twin[b2], lj};
  auto place = [&t](int slot, int tail, const Side& side) {
    t.tail[slot] = tail;
    t.twin[slot] = side.twin;
    t.length[slot] = side.length;
    if (side.twin >= 0) t.twin[side.twin] = slot;
  };
  t.tail[a] = l;
  t.tail[b] = k;
  t.length[a] = t.length[b] = kl;
  place(a1, k, ki_side);
  place(a2, i, il_side);
  place(b1, l, lj_side);
  place(b2, j, jk_side);
  ++t.flips;
  return true;
}

}  // namespace

IntrinsicTriangulation intrinsic_delaunay(const TriMesh& mesh) {
  IntrinsicTriangulation t = intrinsic_triangulation(mesh);
  std::vector<int> pending;
  for (int h = 0; h < t.num_halfedges(); ++h)
    if (t.twin[h] > h) pending.push_back(h);
  // Lawson's flips terminate (each raises the triangulation's angle vector);
  // the cap only guards against rounding cycling between two near-cocircular
  // configurations.
  long long budget = 100LL * t.num_halfedges() + 1000;
  while (!pending.empty() && budget-- > 0) {
    const int a = pending.back();
    pending.pop_back();
    if (t.twin[a] < 0 || is_delaunay(t, a)) continue;
    if (!flip(t, a)) continue;
    const int b = t.twin[a];
    for (int h : {TriMesh::next(a), TriMesh::prev(a), TriMesh::next(b), TriMesh::prev(b)})
      if (t.twin[h] >= 0) pending.push_back(h);
  }
  return t;
}

}  // namespace ssq::laplacian
