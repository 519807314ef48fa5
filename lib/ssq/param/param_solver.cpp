#include "ssq/param/param_solver.h"

#include <umfpack.h>

#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <complex>
#include <mutex>
#include <string>

#include "ssq/util/errors.h"

namespace ssq::param {
namespace {

using mesh::TriMesh;

double cot_at(const TriMesh& mesh, int h) {  // cotangent of the angle opposite half-edge h
  const Eigen::Vector3d o = mesh.position(mesh.opposite(h));
  const Eigen::Vector3d a = mesh.position(mesh.tail(h)) - o, b = mesh.position(mesh.head(h)) - o;
  const double s = a.cross(b).norm();
  return s > 1e-300 ? a.dot(b) / s : 0.0;
}

// A rotation by kπ/2 of (s, t) is the product of s + it by i^k.
std::complex<double> rotation_factor(int k) {
  static const std::complex<double> powers[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return powers[((k % 4) + 4) % 4];
}

}  // namespace

EdgeWeights harmonic_weights(const mesh::TriMesh& mesh) {
  EdgeWeights out;
  out.weight.assign(mesh.num_halfedges(), 0.0);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const mesh::HalfedgeFan fan = mesh.outgoing_halfedges(v);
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
        const double delta = mesh.corner_angle(h), gamma = mesh.corner_angle(TriMesh::next(mesh.twin(h)));
        out.weight[h] = (std::tan(delta / 2) + std::tan(gamma / 2)) / std::max(len, 1e-300);
      }
    }
    double sum = 0;
    for (int h : fan) sum += out.weight[h];
    for (int h : fan) out.weight[h] /= sum;
  }
  return out;
}

namespace {

// UMFPACK's dense kernels call the system BLAS, which need not be safe to
// call from several threads at once (OpenBLAS built without threads is
// not): parameterizations relaxed in parallel (ssq-select) factor one at a
// time. The mutex also guards the symbolic analysis below.
std::mutex g_umfpack;

// The symbolic analysis of the last pattern factored, shared by every solver
// of the process: every complex on a mesh has the mesh's pattern, and
// ssq-select relaxes dozens of them. 64-bit UMFPACK: the LU factors of a
// million-vertex mesh exceed 32-bit indexing.
struct SymbolicAnalysis {
  std::vector<SuiteSparse_long> Ap, Ai;
  void* symbolic = nullptr;
  ~SymbolicAnalysis() {
    if (symbolic) umfpack_zl_free_symbolic(&symbolic);
  }
};
SymbolicAnalysis g_symbolic;

std::string umfpack_failure(const std::string& what, SuiteSparse_long status, int unknowns) {
  std::string text = "UMFPACK " + what + " of the parameterization system (" + std::to_string(unknowns) +
                     " unknowns) failed (status " + std::to_string(status) + ")";
  if (status == UMFPACK_ERROR_out_of_memory) text += ": out of memory";
  if (status == UMFPACK_WARNING_singular_matrix) text += ": singular";
  return text;
}

}  // namespace

void ParamSolver::solve(Atlas& atlas, const EdgeWeights& weights) {
  const auto start = std::chrono::steady_clock::now();
  const TriMesh& mesh = atlas.mesh();
  const int nv = mesh.num_vertices();
  int regular = 0;
  for (int v = 0; v < nv; ++v) regular += !atlas.is_node_vertex(v);
  if (regular == 0) return;
  // The transitions are rotations by kπ/2 and translations, so with z = s + it
  // Eq. 7 is an n×n complex system on the mesh's pattern instead of a 2n×2n
  // real one with 2×2 blocks: a quarter of the nonzeros and about half the
  // factorization work. A node's coordinates are known (its corners) and go
  // to the right-hand side; its own row is the identity and its columns hold
  // explicit zeros, so that the pattern is the mesh's whatever the complex:
  // node moves and swaps keep the symbolic analysis.
  using Complex = std::complex<double>;
  std::vector<Eigen::Triplet<Complex>> triplets;
  triplets.reserve(static_cast<std::size_t>(nv) * 8);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nv);
  for (int v = 0; v < nv; ++v) {
    triplets.emplace_back(v, v, 1.0);
    const bool node = atlas.is_node_vertex(v);
    for (int h : mesh.outgoing_halfedges(v)) {
      const int j = mesh.head(h);
      Complex entry = 0;
      if (!node) {
        const double w = weights.weight[h];
        if (atlas.is_node_vertex(j)) {
          const Eigen::Vector2d corner = atlas.node_point(h);
          rhs[v] += w * Complex(corner.x(), corner.y());
        } else {
          const Transition T = atlas.transition(h);
          entry = -w * rotation_factor(T.rotation);
          rhs[v] += w * Complex(T.translation.x(), T.translation.y());
        }
      }
      triplets.emplace_back(v, j, entry);
    }
  }
  Eigen::SparseMatrix<Complex> A(nv, nv);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  std::vector<SuiteSparse_long> Ap(A.outerIndexPtr(), A.outerIndexPtr() + nv + 1);
  std::vector<SuiteSparse_long> Ai(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  // Packed complex arrays (real and imaginary parts interleaved), as std::complex lays them out.
  double* Ax = reinterpret_cast<double*>(A.valuePtr());
  SymbolicAnalysis& s = g_symbolic;
  const std::lock_guard<std::mutex> lock(g_umfpack);
  reused_ = s.symbolic && s.Ap == Ap && s.Ai == Ai;
  double info[UMFPACK_INFO], control[UMFPACK_CONTROL];
  umfpack_zl_defaults(control);
  // Nested dissection (METIS) on A + Aᵀ: on the 70k-vertex torus the LU
  // factors have 20 % fewer nonzeros than with AMD and factor in 0.60 s
  // instead of 0.98 s (the bunny: 0.33 → 0.22 s); on the dragon both are alike.
  control[UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS;
  if (!reused_) {
    if (s.symbolic) umfpack_zl_free_symbolic(&s.symbolic);
    s.symbolic = nullptr;
    const SuiteSparse_long status =
        umfpack_zl_symbolic(nv, nv, Ap.data(), Ai.data(), Ax, nullptr, &s.symbolic, control, info);
    if (status != UMFPACK_OK) throw NumericalError(umfpack_failure("symbolic analysis", status, 2 * regular));
    s.Ap.swap(Ap);
    s.Ai.swap(Ai);
  }
  void* numeric = nullptr;
  const SuiteSparse_long status =
      umfpack_zl_numeric(s.Ap.data(), s.Ai.data(), Ax, nullptr, s.symbolic, &numeric, control, info);
  if (status != UMFPACK_OK) {
    if (numeric) umfpack_zl_free_numeric(&numeric);
    throw NumericalError(umfpack_failure("factorization", status, 2 * regular));
  }
  Eigen::VectorXcd x(nv);
  const SuiteSparse_long solved =
      umfpack_zl_solve(UMFPACK_A, s.Ap.data(), s.Ai.data(), Ax, nullptr, reinterpret_cast<double*>(x.data()), nullptr,
                       reinterpret_cast<const double*>(rhs.data()), nullptr, numeric, control, info);
  umfpack_zl_free_numeric(&numeric);
  if (solved != UMFPACK_OK || !x.allFinite()) throw NumericalError(umfpack_failure("solve", solved, 2 * regular));
  for (int v = 0; v < nv; ++v)
    if (!atlas.is_node_vertex(v)) atlas.set_uv(v, Eigen::Vector2d(x[v].real(), x[v].imag()));
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ssq::param
