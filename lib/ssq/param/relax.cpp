#include "ssq/param/relax.h"

#include <umfpack.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <map>
#include <mutex>
#include <queue>
#include <unordered_map>
#include <string>
#include <tuple>

#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::param {
namespace {

using mesh::TriMesh;

double cot_at(const TriMesh& mesh, int h) {  // cotangent of the angle opposite half-edge h
  const Eigen::Vector3d o = mesh.position(mesh.opposite(h));
  const Eigen::Vector3d a = mesh.position(mesh.tail(h)) - o, b = mesh.position(mesh.head(h)) - o;
  const double s = a.cross(b).norm();
  return s > 1e-300 ? a.dot(b) / s : 0.0;
}

double angle_at(const TriMesh& mesh, int h) {  // interior angle at tail(h) in face(h)
  const Eigen::Vector3d p = mesh.position(mesh.tail(h));
  const Eigen::Vector3d a = mesh.position(mesh.head(h)) - p, b = mesh.position(mesh.opposite(h)) - p;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// 2×2 rotation block R^k.
Eigen::Matrix2d rotation_block(int k) {
  Eigen::Matrix2d R;
  switch (k % 4) {
    case 1: R << 0, -1, 1, 0; break;
    case 2: R << -1, 0, 0, -1; break;
    case 3: R << 0, 1, -1, 0; break;
    default: R << 1, 0, 0, 1;
  }
  return R;
}

int find_halfedge(const TriMesh& mesh, int from, int to) {
  for (int h : mesh.outgoing_halfedges(from))
    if (mesh.head(h) == to) return h;
  return -1;
}

}  // namespace

EdgeWeights harmonic_weights(const mesh::TriMesh& mesh) {
  EdgeWeights out;
  out.weight.assign(mesh.num_halfedges(), 0.0);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const std::vector<int> fan = mesh.outgoing_halfedges(v);
    bool positive = true;
    for (int h : fan) {
      const double w = 0.5 * (cot_at(mesh, h) + cot_at(mesh, mesh.twin(h)));
      out.weight[h] = w;
      positive = positive && w > 1e-12;
    }
    if (!positive) {
      ++out.mean_value_vertices;
      for (int h : fan) {
        // Mean-value weight: (tan(δ/2) + tan(γ/2)) / |e|, δ and γ the angles at v beside edge h.
        const double len = (mesh.position(mesh.head(h)) - mesh.position(v)).norm();
        // δ in face(h); γ in the face of twin(h), whose half-edge leaving v is next(twin(h)).
        const double delta = angle_at(mesh, h), gamma = angle_at(mesh, TriMesh::next(mesh.twin(h)));
        out.weight[h] = (std::tan(delta / 2) + std::tan(gamma / 2)) / std::max(len, 1e-300);
      }
    }
    double sum = 0;
    for (int h : fan) sum += out.weight[h];
    for (int h : fan) out.weight[h] /= sum;
  }
  return out;
}

Distortion measure_distortion(const Atlas& atlas) {
  const TriMesh& mesh = atlas.mesh();
  Distortion d;
  double total_area = 0, weighted = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto q = atlas.face_uv(f);
    const Eigen::Vector3d p0 = mesh.position(mesh.F()(f, 0)), e1 = mesh.position(mesh.F()(f, 1)) - p0,
                          e2 = mesh.position(mesh.F()(f, 2)) - p0;
    const double area = 0.5 * e1.cross(e2).norm();
    total_area += area;
    double value = kDistortionCap;
    const double l1 = e1.norm();
    if (area > 1e-300 && l1 > 0) {
      const Eigen::Vector3d x = e1 / l1;
      const Eigen::Vector3d y = (e2 - e2.dot(x) * x).normalized();
      Eigen::Matrix2d P, Q;
      P << l1, e2.dot(x), 0, e2.dot(y);
      Q.col(0) = q[1] - q[0];
      Q.col(1) = q[2] - q[0];
      const Eigen::Matrix2d J = Q * P.inverse();
      const double det = J.determinant();
      if (det > 0) {
        // Singular values from ‖J‖_F² = σ1² + σ2² and det = σ1σ2.
        const double fro2 = J.squaredNorm();
        const double disc = std::sqrt(std::max(0.0, fro2 * fro2 - 4 * det * det));
        const double s1 = std::sqrt((fro2 + disc) / 2), s2 = det / s1;
        if (s2 > 0) value = std::min(kDistortionCap, s1 / s2 + s2 / s1);
      } else {
        ++d.flipped;
      }
    } else {
      ++d.flipped;
    }
    weighted += area * value;
    d.max = std::max(d.max, value);
  }
  d.mean = total_area > 0 ? weighted / total_area : 0;
  return d;
}

// 64-bit UMFPACK: the LU factors of a million-vertex mesh exceed 32-bit indexing.
struct ParamSolver::State {
  std::vector<SuiteSparse_long> Ap, Ai;
  void* symbolic = nullptr;
  ~State() {
    if (symbolic) umfpack_dl_free_symbolic(&symbolic);
  }
};

namespace {

// UMFPACK's dense kernels call the system BLAS, which need not be safe to
// call from several threads at once (OpenBLAS built without threads is
// not): parameterizations relaxed in parallel (ssq-select) factor one at a time.
std::mutex g_umfpack;

std::string umfpack_failure(const std::string& what, SuiteSparse_long status, int unknowns) {
  std::string text = "UMFPACK " + what + " of the parameterization system (" + std::to_string(unknowns) +
                     " unknowns) failed (status " + std::to_string(status) + ")";
  if (status == UMFPACK_ERROR_out_of_memory) text += ": out of memory";
  if (status == UMFPACK_WARNING_singular_matrix) text += ": singular";
  return text;
}

}  // namespace

ParamSolver::ParamSolver() : state_(std::make_unique<State>()) {}
ParamSolver::~ParamSolver() = default;

void ParamSolver::solve(Atlas& atlas, const EdgeWeights& weights) {
  const auto start = std::chrono::steady_clock::now();
  const TriMesh& mesh = atlas.mesh();
  const int nv = mesh.num_vertices();
  std::vector<int> index(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (!atlas.is_node_vertex(v)) index[v] = n++;
  if (n == 0) return;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(n) * 30);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n);
  for (int v = 0; v < nv; ++v) {
    const int r = index[v];
    if (r < 0) continue;
    triplets.emplace_back(2 * r, 2 * r, 1.0);
    triplets.emplace_back(2 * r + 1, 2 * r + 1, 1.0);
    for (int h : mesh.outgoing_halfedges(v)) {
      const int j = mesh.head(h);
      const double w = weights.weight[h];
      if (index[j] < 0) {
        rhs.segment<2>(2 * r) += w * atlas.node_point(h);
        continue;
      }
      const Transition T = atlas.transition(h);
      const Eigen::Matrix2d R = rotation_block(T.rotation);
      // All four entries, zeros included, so that the pattern does not depend on the rotations.
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) triplets.emplace_back(2 * r + a, 2 * index[j] + b, -w * R(a, b));
      rhs.segment<2>(2 * r) += w * T.translation;
    }
  }
  Eigen::SparseMatrix<double> A(2 * n, 2 * n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  std::vector<SuiteSparse_long> Ap(A.outerIndexPtr(), A.outerIndexPtr() + 2 * n + 1);
  std::vector<SuiteSparse_long> Ai(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  State& s = *state_;
  const std::lock_guard<std::mutex> lock(g_umfpack);
  reused_ = s.symbolic && s.Ap == Ap && s.Ai == Ai;
  double info[UMFPACK_INFO], control[UMFPACK_CONTROL];
  umfpack_dl_defaults(control);
  if (!reused_) {
    if (s.symbolic) umfpack_dl_free_symbolic(&s.symbolic);
    s.symbolic = nullptr;
    const SuiteSparse_long status =
        umfpack_dl_symbolic(2 * n, 2 * n, Ap.data(), Ai.data(), A.valuePtr(), &s.symbolic, control, info);
    if (status != UMFPACK_OK) throw NumericalError(umfpack_failure("symbolic analysis", status, 2 * n));
    s.Ap.swap(Ap);
    s.Ai.swap(Ai);
  }
  void* numeric = nullptr;
  const SuiteSparse_long status =
      umfpack_dl_numeric(s.Ap.data(), s.Ai.data(), A.valuePtr(), s.symbolic, &numeric, control, info);
  if (status != UMFPACK_OK) {
    if (numeric) umfpack_dl_free_numeric(&numeric);
    throw NumericalError(umfpack_failure("factorization", status, 2 * n));
  }
  Eigen::VectorXd x(2 * n);
  const SuiteSparse_long solved = umfpack_dl_solve(UMFPACK_A, s.Ap.data(), s.Ai.data(), A.valuePtr(), x.data(), rhs.data(),
                                                   numeric, control, info);
  umfpack_dl_free_numeric(&numeric);
  if (solved != UMFPACK_OK || !x.allFinite()) throw NumericalError(umfpack_failure("solve", solved, 2 * n));
  for (int v = 0; v < nv; ++v)
    if (index[v] >= 0) atlas.set_uv(v, x.segment<2>(2 * index[v]));
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

FaceCharts face_charts(const Atlas& atlas) {
  const TriMesh& mesh = atlas.mesh();
  FaceCharts charts;
  charts.face_patch.resize(mesh.num_faces());
  charts.face_uv.resize(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    int k = 0;
    while (k < 3 && atlas.is_node_vertex(mesh.F()(f, k))) ++k;
    if (k == 3) {
      charts.face_patch[f] = atlas.face_frame(f);
      charts.face_uv[f] = atlas.face_uv(f);
    } else {
      charts.face_patch[f] = atlas.vertex_patch(mesh.F()(f, k));
      charts.face_uv[f] = atlas.face_uv_in_vertex_chart(f, k);
    }
  }
  return charts;
}

std::vector<SideGluing> side_gluings(const Atlas& atlas) {
  std::vector<SideGluing> out(4 * atlas.num_patches());
  for (int p = 0; p < atlas.num_patches(); ++p)
    for (int k = 0; k < 4; ++k) out[4 * p + k] = {atlas.side(p, k).neighbour, atlas.side(p, k).to_this};
  return out;
}

namespace {

// Shortest chain of mesh edges from a to b (breadth first), at most
// max_hops edges long; empty when b is further.
std::vector<int> shortest_path(const TriMesh& mesh, int a, int b, int max_hops) {
  std::unordered_map<int, int> parent{{a, a}};
  std::vector<int> frontier{a};
  for (int hop = 0; hop < max_hops && !parent.count(b) && !frontier.empty(); ++hop) {
    std::vector<int> next;
    for (int v : frontier)
      for (int h : mesh.outgoing_halfedges(v)) {
        const int w = mesh.head(h);
        if (parent.emplace(w, v).second) next.push_back(w);
      }
    frontier.swap(next);
  }
  if (!parent.count(b)) return {};
  std::vector<int> path;
  for (int v = b; v != a; v = parent.at(v)) path.push_back(v);
  path.push_back(a);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

// Arcs sharing a first vertex u are ordered by how they leave u
// (counter-clockwise around u from the node); the assignment of distinct
// neighbours is order-preserving and moves arcs the least total ring distance.
void separate_at_nodes(const Atlas& atlas, std::vector<std::vector<int>>& paths) {
  const TriMesh& mesh = atlas.mesh();
  for (const auto& node : atlas.complex().nodes) {
    const int n = node.vertex;
    const std::vector<int> ring = mesh.one_ring(n);
    const int m = static_cast<int>(ring.size());
    struct Leaving {
      int arc;
      bool reversed;
      int slot;     // ring index of the first step
      int lateral;  // order among arcs with the same first step
      std::vector<int> path;  // oriented away from n
    };
    std::vector<Leaving> leaving;
    for (int a = 0; a < static_cast<int>(paths.size()); ++a)
      for (bool reversed : {false, true}) {
        std::vector<int> path = paths[a];
        if (reversed) std::reverse(path.begin(), path.end());
        if (path.size() < 3 || path.front() != n || path.back() == n) continue;  // loops keep their ends
        const int slot = static_cast<int>(std::find(ring.begin(), ring.end(), path[1]) - ring.begin());
        const std::vector<int> around = mesh.one_ring(path[1]);
        const int k = static_cast<int>(around.size());
        const int from = static_cast<int>(std::find(around.begin(), around.end(), n) - around.begin());
        const int to = static_cast<int>(std::find(around.begin(), around.end(), path[2]) - around.begin());
        leaving.push_back({a, reversed, slot, (to - from + k) % k, path});
      }
    const int k = static_cast<int>(leaving.size());
    std::vector<int> uses(m, 0);
    for (const auto& e : leaving) ++uses[e.slot];
    if (k > m || std::all_of(uses.begin(), uses.end(), [](int u) { return u <= 1; })) continue;
    std::sort(leaving.begin(), leaving.end(),
              [](const Leaving& x, const Leaving& y) { return std::tie(x.slot, x.lateral) < std::tie(y.slot, y.lateral); });
    // Order-preserving assignment of distinct slots, least total ring distance
    // moved, over every slot for the first arc (dynamic programming).
    constexpr int kInfinity = 1 << 28;
    auto cost = [&](int r, int j) {
      if (j == leaving[r].slot) return 0;
      if (atlas.is_node_vertex(ring[j])) return kInfinity;
      const int d = std::abs(j - leaving[r].slot);
      return std::min(d, m - d);
    };
    int best_total = kInfinity;
    std::vector<int> best_slots;
    for (int s0 = 0; s0 < m; ++s0) {
      // total[r][d]: best cost of arcs 0..r with arc r at offset d from s0.
      std::vector<std::vector<int>> total(k, std::vector<int>(m, kInfinity)), from(k, std::vector<int>(m, -1));
      total[0][0] = cost(0, s0);
      for (int r = 1; r < k; ++r)
        for (int d = r; d < m; ++d) {
          const int here = cost(r, (s0 + d) % m);
          if (here >= kInfinity) continue;
          for (int q = r - 1; q < d; ++q)
            if (total[r - 1][q] < kInfinity && total[r - 1][q] + here < total[r][d])
              total[r][d] = total[r - 1][q] + here, from[r][d] = q;
        }
      int end = -1;
      for (int d = k - 1; d < m; ++d)
        if (total[k - 1][d] < kInfinity && (end < 0 || total[k - 1][d] < total[k - 1][end])) end = d;
      if (end < 0 || total[k - 1][end] >= best_total) continue;
      best_total = total[k - 1][end];
      best_slots.assign(k, 0);
      for (int r = k - 1, d = end; r >= 0; d = from[r][d], --r) best_slots[r] = (s0 + d) % m;
    }
    if (best_slots.empty()) continue;
    for (int r = 0; r < k; ++r) {
      const Leaving& e = leaving[r];
      const int j = best_slots[r];
      if (j == e.slot) continue;
      // n → ring[j], then round the ring towards the old first vertex until a
      // vertex of the old path is adjacent, and on along the old path.
      const int step = ((e.slot - j + m) % m) <= m / 2 ? 1 : m - 1;
      std::vector<int> rerouted{n};
      for (int x = j;; x = (x + step) % m) {
        rerouted.push_back(ring[x]);
        int join = -1;
        for (int q = std::min<int>(static_cast<int>(e.path.size()) - 1, 6); q >= 1 && join < 0; --q)
          if (e.path[q] == ring[x] || find_halfedge(mesh, ring[x], e.path[q]) >= 0) join = q;
        if (join >= 0) {
          rerouted.insert(rerouted.end(), e.path.begin() + join + (e.path[join] == ring[x] ? 1 : 0), e.path.end());
          break;
        }
      }
      if (e.reversed) std::reverse(rerouted.begin(), rerouted.end());
      paths[e.arc] = rerouted;
    }
  }
}

std::vector<std::vector<int>> trace_arcs(const Atlas& atlas, const ChartLocator& locator) {
  const TriMesh& mesh = atlas.mesh();
  const auto& c = atlas.complex();
  std::vector<std::vector<int>> out(c.arcs.size());
  // The left side of each arc: the patch side running along it.
  std::vector<std::pair<int, int>> left(c.arcs.size(), {-1, -1});
  for (int p = 0; p < atlas.num_patches(); ++p)
    for (int k = 0; k < 4; ++k)
      if (atlas.side(p, k).forward) left[c.patches[p].arcs[k]] = {p, k};
  for (int a = 0; a < static_cast<int>(c.arcs.size()); ++a) {
    const auto [p, k] = left[a];
    const int from = c.nodes[c.arcs[a].nodes[0]].vertex, to = c.nodes[c.arcs[a].nodes[1]].vertex;
    const int samples = std::max(32, 3 * static_cast<int>(c.arcs[a].path.size()));
    std::vector<int> chain{from};
    for (int i = 1; i < samples; ++i) {
      const double s = static_cast<double>(i) / samples;
      const Eigen::Vector2d x = (1 - s) * square_corner(k) + s * square_corner(k + 1);
      const auto hit = locator.locate(p, x);
      if (hit.face < 0) continue;
      int corner;
      hit.barycentric.maxCoeff(&corner);
      const int v = mesh.F()(hit.face, corner);
      if (v != chain.back()) chain.push_back(v);
    }
    chain.push_back(to);
    // Connect consecutive vertices by edges, then cut loops.
    // Samples that jump far (a fold) are skipped; the last step always connects.
    std::vector<int> path{chain.front()};
    for (std::size_t i = 1; i < chain.size(); ++i) {
      if (chain[i] == path.back()) continue;
      const bool last = i + 1 == chain.size();
      const auto piece = shortest_path(mesh, path.back(), chain[i], last ? mesh.num_vertices() : 8);
      if (!piece.empty()) path.insert(path.end(), piece.begin() + 1, piece.end());
    }
    std::vector<int> simple;
    std::map<int, std::size_t> position;
    for (int v : path) {
      auto it = position.find(v);
      if (it != position.end()) {
        for (std::size_t j = it->second + 1; j < simple.size(); ++j) position.erase(simple[j]);
        simple.resize(it->second + 1);
        continue;
      }
      position[v] = simple.size();
      simple.push_back(v);
    }
    if (from == to && simple.size() == 1) simple = path;  // a loop arc keeps its cycle
    out[a] = simple;
  }
  return out;
}

int count_merged_edges(const mesh::TriMesh& mesh, const std::vector<std::vector<int>>& paths) {
  std::vector<int> uses(mesh.num_edges(), 0);
  for (const auto& path : paths) {
    std::vector<int> edges;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const int h = find_halfedge(mesh, path[i], path[i + 1]);
      if (h >= 0) edges.push_back(mesh.edge(h));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (int e : edges) ++uses[e];
  }
  return static_cast<int>(std::count_if(uses.begin(), uses.end(), [](int u) { return u > 1; }));
}

namespace {

constexpr int kPatience = 3;

// How far the node at vertex n is from where the parameterization wants it:
// the incident sectors are unfolded around the node, mapped by z^(4/k) so
// that the k right-angled corners fill the plane, and the node's harmonic
// average of its neighbours' images is measured (and mapped back by |·|^(k/4)).
double node_offset(const Atlas& atlas, const EdgeWeights& weights, int n, int valence) {
  const TriMesh& mesh = atlas.mesh();
  const std::vector<int> fan = mesh.outgoing_halfedges(n);
  const double power = 4.0 / std::max(valence, 1);
  std::complex<double> sum = 0;
  double phi = 0;
  for (std::size_t i = 0; i < fan.size(); ++i) {
    const int h = fan[i], f = TriMesh::face(h), k = h % 3;
    const auto q = atlas.face_uv(f);
    const Eigen::Vector2d a = q[(k + 1) % 3] - q[k], b = q[(k + 2) % 3] - q[k];
    if (i == 0) phi = std::atan2(a.y(), a.x());
    const double r = a.norm();
    sum += weights.weight[h] * std::polar(std::pow(r, power), phi * power);
    phi += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return std::pow(std::abs(sum), 1.0 / power);
}

int node_valence(const complex::Complex& c, int node) {
  int k = 0;
  for (const auto& patch : c.patches)
    for (int corner : patch.nodes) k += corner == node;
  return k;
}

// §5.2.2 on the re-traced arcs: a node whose incident arcs merge moves to the
// branch point (where they diverge) that is closest to its corner, if that is
// closer than the node itself; any other node moves to the adjacent vertex
// closest to its corner when that is closer. Returns the number of one-edge moves.
int relocate_nodes(Atlas& atlas, const EdgeWeights& weights, const std::vector<std::vector<int>>& traced) {
  const TriMesh& mesh = atlas.mesh();
  const complex::Complex c = atlas.complex();
  // Incident traced paths of each node, oriented away from it.
  std::vector<std::vector<std::vector<int>>> leaving(c.nodes.size());
  for (int a = 0; a < static_cast<int>(c.arcs.size()); ++a) {
    const auto& path = traced[a];
    if (path.size() < 2) continue;
    leaving[c.arcs[a].nodes[0]].push_back(path);
    leaving[c.arcs[a].nodes[1]].push_back(std::vector<int>(path.rbegin(), path.rend()));
  }
  int moves = 0;
  for (int node = 0; node < static_cast<int>(c.nodes.size()); ++node) {
    const int n = atlas.complex().nodes[node].vertex;
    if (!atlas.is_node_vertex(n)) continue;
    const double own = node_offset(atlas, weights, n, node_valence(c, node));
    // Branch points of merging paths, each with the prefix leading to it.
    std::vector<std::vector<int>> targets;
    const auto& paths = leaving[node];
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (std::size_t j = i + 1; j < paths.size(); ++j) {
        std::size_t m = 1;
        while (m < paths[i].size() && m < paths[j].size() && paths[i][m] == paths[j][m]) ++m;
        if (m > 1) targets.emplace_back(paths[i].begin(), paths[i].begin() + m);
      }
    if (targets.empty())
      for (int w : mesh.one_ring(n))
        if (!atlas.is_node_vertex(w)) targets.push_back({n, w});
    double best = own;
    const std::vector<int>* best_target = nullptr;
    for (const auto& target : targets) {
      // The node's corner carried along the prefix into the branch point's chart.
      bool ok = true;
      Eigen::Vector2d corner = atlas.node_point_from(target[1], n);
      for (std::size_t i = 2; i < target.size() && ok; ++i) {
        if (atlas.is_node_vertex(target[i])) ok = false;
        else corner = atlas.transition(find_halfedge(mesh, target[i], target[i - 1])).apply(corner);
      }
      if (!ok) continue;
      const double distance = (atlas.uv(target.back()) - corner).norm();
      if (distance < best) best = distance, best_target = &target;
    }
    if (!best_target) continue;
    for (std::size_t i = 1; i < best_target->size(); ++i) {
      if (!atlas.move_node((*best_target)[i - 1], (*best_target)[i])) break;
      ++moves;
    }
  }
  return moves;
}

}  // namespace

RelaxResult relax(const mesh::TriMesh& mesh, const complex::Complex& complex, const RelaxOptions& options) {
  RelaxResult result;
  auto atlas = std::make_unique<Atlas>(mesh, complex);
  const EdgeWeights weights = harmonic_weights(mesh);
  result.mean_value_vertices = weights.mean_value_vertices;
  result.chart_defects = atlas->chart_defects();
  ParamSolver solver;
  std::unique_ptr<Atlas> best;
  Distortion best_distortion;
  int best_merged = 0;
  int stale = 0;  // iterations since the last improvement
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    IterationRecord record;
    record.iteration = iteration;
    solver.solve(*atlas, weights);
    record.solve_seconds = solver.last_seconds();
    record.reused_symbolic = solver.last_reused_pattern();
    record.distortion = measure_distortion(*atlas);
    record.swaps = atlas->swap_out_of_range();
    record.swaps += atlas->regrow_patches();
    const FaceCharts charts = face_charts(*atlas);
    const ChartLocator locator(mesh, charts, side_gluings(*atlas));
    const auto traced = trace_arcs(*atlas, locator);
    auto separated = traced;
    separate_at_nodes(*atlas, separated);
    record.merged_edges = count_merged_edges(mesh, separated);
    // Better = fewer flipped triangles, then fewer merged arc edges, then lower distortion.
    const auto rank = [](const Distortion& d, int merged) { return std::make_tuple(d.flipped, merged); };
    const bool improved =
        !best || rank(record.distortion, record.merged_edges) < rank(best_distortion, best_merged) ||
        (rank(record.distortion, record.merged_edges) == rank(best_distortion, best_merged) &&
         record.distortion.mean < best_distortion.mean * (1 - 1e-4));
    if (improved) {
      best = std::make_unique<Atlas>(*atlas);
      best_distortion = record.distortion;
      best_merged = record.merged_edges;
    }
    stale = improved ? 0 : stale + 1;
    if (options.relocate) record.relocations = relocate_nodes(*atlas, weights, traced);
    result.iterations.push_back(record);
    const std::string status = "iteration " + std::to_string(iteration) + ": distortion " +
                               std::to_string(record.distortion.mean) + ", " +
                               std::to_string(record.distortion.flipped) + " flipped, " +
                               std::to_string(record.swaps) + " swaps, " + std::to_string(record.relocations) +
                               " node moves, " + std::to_string(record.merged_edges) + " merged edges, solve " +
                               std::to_string(record.solve_seconds) + " s";
    log::info(status);
    // A node move can make things worse before a later one makes them better
    // (a node sliding along merged paths): stop after a few iterations
    // without improvement, keeping the best parameterization seen.
    if (stale >= kPatience || record.relocations == 0) {
      result.converged = true;
      break;
    }
  }
  result.atlas = std::move(best);
  result.distortion = best_distortion;
  result.relaxed = result.atlas->complex();
  const FaceCharts charts = face_charts(*result.atlas);
  const ChartLocator locator(mesh, charts, side_gluings(*result.atlas));
  auto traced = trace_arcs(*result.atlas, locator);
  separate_at_nodes(*result.atlas, traced);
  for (std::size_t a = 0; a < traced.size(); ++a) result.relaxed.arcs[a].path = traced[a];
  result.relaxed.vertex_patch = result.atlas->vertex_patches();
  result.merged_edges = count_merged_edges(mesh, traced);
  for (int v = 0; v < mesh.num_vertices(); ++v) result.unknowns += !result.atlas->is_node_vertex(v);
  return result;
}

}  // namespace ssq::param
