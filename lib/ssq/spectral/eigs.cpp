#include "ssq/spectral/eigs.h"

#include <arpack.h>

#include <cholmod.h>
#include <umfpack.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <future>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::spectral {
namespace {

using Clock = std::chrono::steady_clock;

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// x ↦ (L − σM)⁻¹ x with one factorization.
class ShiftedInverse {
 public:
  virtual ~ShiftedInverse() = default;
  virtual void solve(const double* b, double* x) const = 0;
  virtual std::string name() const = 0;
};

// CHOLMOD, called directly rather than through Eigen's wrapper so that the
// solve workspaces are allocated once (per-solve allocations of n doubles
// cost page faults that were a tenth of the whole run at 50k vertices).
// Either supernodal LLᵀ (positive definite only) or simplicial LDLᵀ without
// pivoting, which also factors an indefinite L − σM and gives its inertia.
class CholmodInverse : public ShiftedInverse {
 public:
  explicit CholmodInverse(bool supernodal_llt) : supernodal_llt_(supernodal_llt) {
    cholmod_start(&common_);
    common_.print = 0;  // failures are reported through our exceptions, not on stderr
  }
  ~CholmodInverse() override {
    cholmod_free_factor(&factor_, &common_);
    cholmod_free_dense(&x_, &common_);
    cholmod_free_dense(&y_, &common_);
    cholmod_free_dense(&e_, &common_);
    cholmod_finish(&common_);
  }
  CholmodInverse(const CholmodInverse&) = delete;
  CholmodInverse& operator=(const CholmodInverse&) = delete;

  // Returns false when the factorization broke down (LLᵀ: A not positive
  // definite; LDLᵀ: a zero pivot). A fill-reducing `ordering` of A's pattern
  // (from ordering() of an earlier factorization) skips the AMD analysis.
  bool factorize(const SparseMatrix& A, const std::vector<int>* ordering = nullptr) {
    lower_ = A.triangularView<Eigen::Lower>();
    lower_.makeCompressed();
    n_ = static_cast<int>(A.rows());
    cholmod_sparse view{};
    view.nrow = view.ncol = n_;
    view.nzmax = lower_.nonZeros();
    view.p = lower_.outerIndexPtr();
    view.i = lower_.innerIndexPtr();
    view.x = lower_.valuePtr();
    view.stype = -1;  // symmetric, lower triangle stored
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1;
    view.packed = 1;
    common_.supernodal = supernodal_llt_ ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
    common_.final_ll = supernodal_llt_;
    common_.quick_return_if_not_posdef = supernodal_llt_;
    if (ordering) {
      common_.nmethods = 1;
      common_.method[0].ordering = CHOLMOD_GIVEN;
      common_.postorder = 0;
      factor_ = cholmod_analyze_p(&view, const_cast<int*>(ordering->data()), nullptr, 0, &common_);
    } else {
      factor_ = cholmod_analyze(&view, &common_);
    }
    if (!factor_) throw NumericalError("CHOLMOD analysis failed (status " + std::to_string(common_.status) + ")");
    cholmod_factorize(&view, factor_, &common_);
    if (common_.status < CHOLMOD_OK) throw NumericalError("CHOLMOD factorization failed (status " + std::to_string(common_.status) + ")");
    if (factor_->minor != factor_->n) return false;
    if (!supernodal_llt_) {
      // Simplicial LDLᵀ keeps D(j) as the first entry of column j.
      const auto* p = static_cast<const int*>(factor_->p);
      const auto* x = static_cast<const double*>(factor_->x);
      for (int j = 0; j < n_; ++j) {
        const double d = x[p[j]];
        if (d == 0 || !std::isfinite(d)) return false;
        negative_pivots_ += d < 0;
      }
    }
    return true;
  }
  void solve(const double* b, double* x) const override {
    cholmod_dense rhs{};
    rhs.nrow = rhs.d = rhs.nzmax = n_;
    rhs.ncol = 1;
    rhs.x = const_cast<double*>(b);
    rhs.xtype = CHOLMOD_REAL;
    rhs.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, factor_, &rhs, nullptr, &x_, nullptr, &y_, &e_, &common_))
      throw NumericalError("CHOLMOD solve failed (status " + std::to_string(common_.status) + ")");
    std::copy_n(static_cast<const double*>(x_->x), n_, x);
  }
  std::string name() const override { return supernodal_llt_ ? "cholmod-supernodal-llt" : "cholmod-simplicial-ldlt"; }
  // Sylvester's law of inertia: the number of eigenvalues below σ (LDLᵀ only).
  int negative_pivots() const { return negative_pivots_; }
  std::vector<int> ordering() const {
    const auto* perm = static_cast<const int*>(factor_->Perm);
    return std::vector<int>(perm, perm + n_);
  }

 private:
  bool supernodal_llt_;
  SparseMatrix lower_;
  int n_ = 0;
  int negative_pivots_ = 0;
  mutable cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
  mutable cholmod_dense* x_ = nullptr;  // solve workspaces, reused by cholmod_solve2
  mutable cholmod_dense* y_ = nullptr;
  mutable cholmod_dense* e_ = nullptr;
};

// UMFPACK, called directly for the same reason (umfpack_di_wsolve takes the workspace).
class LuInverse : public ShiftedInverse {
 public:
  ~LuInverse() override {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
  }
  LuInverse() = default;
  LuInverse(const LuInverse&) = delete;
  LuInverse& operator=(const LuInverse&) = delete;

  // Returns false when A is singular; throws on other UMFPACK failures.
  bool factorize(SparseMatrix A) {
    matrix_ = std::move(A);
    matrix_.makeCompressed();
    const int n = static_cast<int>(matrix_.rows());
    umfpack_di_defaults(control_);
    // No iterative refinement: it doubles the cost of each solve, and the
    // Lanczos iteration tolerates the backward error of the LU solve (the
    // residuals reported are computed afresh from L and M).
    control_[UMFPACK_IRSTEP] = 0;
    control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    double info[UMFPACK_INFO];
    void* symbolic = nullptr;
    status_ = umfpack_di_symbolic(n, n, matrix_.outerIndexPtr(), matrix_.innerIndexPtr(), matrix_.valuePtr(),
                                  &symbolic, control_, info);
    if (status_ != UMFPACK_OK) throw NumericalError("UMFPACK analysis failed (status " + std::to_string(status_) + ")");
    status_ = umfpack_di_numeric(matrix_.outerIndexPtr(), matrix_.innerIndexPtr(), matrix_.valuePtr(), symbolic,
                                 &numeric_, control_, info);
    umfpack_di_free_symbolic(&symbolic);
    if (status_ == UMFPACK_WARNING_singular_matrix) return false;
    if (status_ != UMFPACK_OK) throw NumericalError("UMFPACK factorization failed (status " + std::to_string(status_) + ")");
    int_work_.resize(n);
    work_.resize(n);
    return true;
  }
  void solve(const double* b, double* x) const override {
    double info[UMFPACK_INFO];
    const int status = umfpack_di_wsolve(UMFPACK_A, matrix_.outerIndexPtr(), matrix_.innerIndexPtr(),
                                         matrix_.valuePtr(), x, b, numeric_, control_, info, int_work_.data(),
                                         work_.data());
    if (status != UMFPACK_OK) throw NumericalError("UMFPACK solve failed (status " + std::to_string(status) + ")");
  }
  std::string name() const override { return "umfpack-lu"; }
  int status() const { return status_; }

 private:
  SparseMatrix matrix_;
  double control_[UMFPACK_CONTROL];
  void* numeric_ = nullptr;
  int status_ = 0;
  mutable std::vector<int> int_work_;
  mutable std::vector<double> work_;  // n doubles suffice without iterative refinement
};

// A fixed, well-spread start vector: deterministic runs, and (unlike the
// constant vector, which is the null space of L) not orthogonal to any
// eigenvector one can expect.
std::vector<double> start_vector(int n) {
  std::vector<double> v(n);
  std::uint64_t state = 0x5353512d65696773ull;  // "SSQ-eigs"
  for (int i = 0; i < n; ++i) {
    // splitmix64
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    v[i] = 2.0 * (static_cast<double>(z >> 11) * 0x1.0p-53) - 1.0;
  }
  return v;
}

std::string arpack_message(int info) {
  switch (info) {
    case 1: return "maximum number of iterations reached";
    case 3: return "no shifts could be applied during a cycle of the implicitly restarted Arnoldi iteration (try a larger ncv)";
    case -8: return "error return from the LAPACK tridiagonal eigenvalue calculation";
    case -9: return "starting vector is zero";
    case -14: return "dsaupd did not find any eigenvalues to sufficient accuracy";
    case -9999: return "could not build a Lanczos factorization";
    default: return "error";
  }
}

// L − σM, or L − σI for the standard problem.
SparseMatrix shifted_matrix(const SparseMatrix& L, const SparseMatrix* M, double sigma) {
  SparseMatrix A;
  if (M) {
    A = L - sigma * *M;
  } else {
    SparseMatrix identity(L.rows(), L.cols());
    identity.setIdentity();
    A = L - sigma * identity;
  }
  A.makeCompressed();
  return A;
}

// Normwise backward error of one solve, ‖Ax − b‖∞ / (‖A‖∞‖x‖∞ + ‖b‖∞): LDLᵀ
// without pivoting can be unstable on an indefinite matrix, and this is
// how we find out.
double backward_error(const SparseMatrix& A, const ShiftedInverse& inverse) {
  const std::vector<double> b = start_vector(static_cast<int>(A.rows()));
  Eigen::VectorXd x(A.rows());
  inverse.solve(b.data(), x.data());
  const Eigen::Map<const Eigen::VectorXd> bv(b.data(), A.rows());
  Eigen::VectorXd row_sums = Eigen::VectorXd::Zero(A.rows());
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) row_sums(it.row()) += std::abs(it.value());
  const double norm_a = row_sums.maxCoeff();
  return (A * x - bv).lpNorm<Eigen::Infinity>() / (norm_a * x.lpNorm<Eigen::Infinity>() + bv.lpNorm<Eigen::Infinity>());
}

constexpr double kMaxBackwardError = 1e-10;

struct Factorized {
  std::unique_ptr<ShiftedInverse> inverse;
  int eigenvalues_below_shift = -1;  // unknown
  std::vector<int> ordering;         // of the CHOLMOD factorization, for the inertia probes
};

Factorized factorize(const SparseMatrix& L, const SparseMatrix* M, double sigma, Factorization choice,
                     bool smallest) {
  SparseMatrix A = shifted_matrix(L, M, sigma);
  const std::string shifted = "L - sigma*" + std::string(M ? "M" : "I") + " (sigma = " + format_number(sigma) + ")";
  const std::string not_psd = " so L is not positive semi-definite and has no well-defined smallest eigenvalues; "
                              "give --sigma to ask for the eigenvalues nearest a value";

  if (choice == Factorization::Cholesky) {
    auto llt = std::make_unique<CholmodInverse>(true);
    if (!llt->factorize(A))
      throw NumericalError("CHOLMOD: " + shifted + " is not positive definite" + (smallest ? "," + not_psd : ""));
    std::vector<int> ordering = llt->ordering();
    return {std::move(llt), 0, std::move(ordering)};
  }
  if (choice == Factorization::Auto || choice == Factorization::Ldlt) {
    auto ldlt = std::make_unique<CholmodInverse>(false);
    const bool factored = ldlt->factorize(A);
    if (factored && smallest && ldlt->negative_pivots() > 0)
      throw NumericalError("CHOLMOD: " + shifted + " has " + std::to_string(ldlt->negative_pivots()) +
                           " negative pivots," + not_psd);
    double error = factored ? backward_error(A, *ldlt) : 1.0;
    if (factored && error <= kMaxBackwardError) {
      const int below = ldlt->negative_pivots();
      std::vector<int> ordering = ldlt->ordering();
      return {std::move(ldlt), below, std::move(ordering)};
    }
    if (choice == Factorization::Ldlt)
      throw NumericalError("CHOLMOD: the LDL^T factorization of " + shifted +
                           (factored ? " is unstable (backward error " + format_number(error) + ")" : " hit a zero pivot") +
                           "; use the LU factorization");
    log::info("LDL^T factorization of " + shifted + (factored ? " is unstable" : " hit a zero pivot") +
              "; using UMFPACK LU");
  }
  auto lu = std::make_unique<LuInverse>();
  if (!lu->factorize(std::move(A)))
    throw NumericalError("UMFPACK: " + shifted + " is singular (status " + std::to_string(lu->status()) +
                         "); sigma is an eigenvalue, move it slightly");
  return {std::move(lu), -1, {}};
}

struct LanczosRun {
  Eigen::VectorXd values;  // as dseupd returns them
  Eigen::MatrixXd vectors;
  int iterations = 0, converged = 0, operator_applications = 0;
};

// ARPACK reverse communication (dsaupd, mode 3: OP = (L − σM)⁻¹M, B = M, or
// OP = (L − σI)⁻¹ for the standard problem). ipntr holds 1-based Fortran
// offsets into workd.
LanczosRun run_lanczos(const ShiftedInverse& inverse, const SparseMatrix* M, int n, int k, int ncv, double tolerance,
                       int max_iterations, double shift, log::Progress& progress) {
  const char* bmat = M ? "G" : "I";
  const char* which = "LM";  // largest |ν| with ν = 1/(λ − σ): the λ nearest σ
  std::vector<double> resid = start_vector(n);
  std::vector<double> basis(static_cast<std::size_t>(n) * ncv);
  std::vector<double> workd(3 * static_cast<std::size_t>(n));
  const int lworkl = ncv * (ncv + 8);
  std::vector<double> workl(lworkl);
  std::vector<double> mass_times_x(M ? n : 0);
  a_int iparam[11] = {};
  a_int ipntr[11] = {};
  iparam[0] = 1;  // exact shifts
  iparam[2] = max_iterations;
  iparam[3] = 1;  // block size
  iparam[6] = 3;  // shift-invert
  a_int ido = 0;
  a_int info = 1;  // resid holds the start vector
  int solves = 0;
  for (;;) {
    dsaupd_c(&ido, bmat, n, which, k, tolerance, resid.data(), ncv, basis.data(), n, iparam, ipntr, workd.data(),
             workl.data(), lworkl, &info);
    if (ido == 99) break;
    const double* x = &workd[ipntr[0] - 1];
    double* y = &workd[ipntr[1] - 1];
    if (ido == -1 || ido == 1) {
      if (!M) {
        inverse.solve(x, y);
      } else if (ido == 1) {
        inverse.solve(&workd[ipntr[2] - 1], y);  // B·x is already at ipntr(3)
      } else {
        Eigen::Map<Eigen::VectorXd>(mass_times_x.data(), n) = *M * Eigen::Map<const Eigen::VectorXd>(x, n);
        inverse.solve(mass_times_x.data(), y);
      }
      ++solves;
      progress.update(std::to_string(solves) + " solves");
    } else if (ido == 2) {
      Eigen::Map<Eigen::VectorXd>(y, n) = *M * Eigen::Map<const Eigen::VectorXd>(x, n);
    } else {
      throw NumericalError("ARPACK dsaupd asked for an unsupported operation (ido = " + std::to_string(ido) + ")");
    }
  }
  LanczosRun run;
  run.iterations = iparam[2];
  run.converged = iparam[4];
  run.operator_applications = iparam[8];
  if (info < 0 || info == 3 || (info == 1 && iparam[4] < k))
    throw NumericalError("ARPACK dsaupd failed (info = " + std::to_string(info) + "): " + arpack_message(info) +
                         "; " + std::to_string(iparam[4]) + " of " + std::to_string(k) + " eigenpairs converged after " +
                         std::to_string(iparam[2]) + " restarts");

  std::vector<a_int> select(ncv);
  run.values.resize(k);
  run.vectors.resize(n, k);
  a_int eupd_info = 0;
  dseupd_c(1, "A", select.data(), run.values.data(), run.vectors.data(), n, shift, bmat, n, which, k, tolerance,
           resid.data(), ncv, basis.data(), n, iparam, ipntr, workd.data(), workl.data(), lworkl, &eupd_info);
  if (eupd_info != 0)
    throw NumericalError("ARPACK dseupd failed (info = " + std::to_string(eupd_info) + "): " +
                         arpack_message(eupd_info));
  if (iparam[4] < k)
    throw NumericalError("ARPACK: only " + std::to_string(iparam[4]) + " of " + std::to_string(k) +
                         " Ritz values converged");
  return run;
}

// Number of eigenvalues below τ by Sylvester's law of inertia (negative
// pivots of the LDLᵀ of L − τM); -1 when that factorization is not reliable.
int eigenvalues_below(const SparseMatrix& L, const SparseMatrix* M, double tau, const std::vector<int>& ordering) {
  const SparseMatrix A = shifted_matrix(L, M, tau);
  CholmodInverse ldlt(false);
  if (!ldlt.factorize(A, ordering.empty() ? nullptr : &ordering) || backward_error(A, ldlt) > kMaxBackwardError)
    return -1;
  return ldlt.negative_pivots();
}

// Whether two of the (sorted) eigenvalues coincide to 1e-8 relative.
bool has_repeated_value(const std::vector<double>& sorted) {
  const double scale = std::max(std::abs(sorted.front()), std::abs(sorted.back()));
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i)
    if (sorted[i + 1] - sorted[i] <= 1e-8 * scale) return true;
  return false;
}

// Lanczos finds one vector per eigenspace in exact arithmetic; the copies of
// a repeated eigenvalue (symmetric shapes) appear only through rounding, so
// ARPACK can converge while missing some. Inertia counts catch that: between
// probes just inside the first and last eigenvalue clusters found (whose
// other copies may legitimately lie beyond k), the number of eigenvalues must
// equal the number found. Returns how many are missing (0 when the counts
// agree or cannot be taken).
int missing_eigenvalues(const SparseMatrix& L, const SparseMatrix* M, const std::vector<double>& sorted,
                        std::optional<double> sigma, int below_shift, double shift,
                        const std::vector<int>& ordering) {
  const int k = static_cast<int>(sorted.size());
  const double scale = std::max(std::abs(sorted.front()), std::abs(sorted.back()));
  const double cluster = 1e-8 * scale;  // eigenvalues closer than this are one cluster
  int first_end = 0;                    // one past the first cluster
  while (first_end < k && sorted[first_end] - sorted.front() <= cluster) ++first_end;
  int last_start = k;                   // start of the last cluster
  while (last_start > 0 && sorted.back() - sorted[last_start - 1] <= cluster) --last_start;
  if (last_start < first_end) return 0;  // one cluster: nothing to count
  const double margin = 1e-6 * scale;
  const double hi = sorted[last_start] - std::min(margin, 0.5 * (sorted[last_start] - sorted[last_start - 1]));
  if (!sigma) {
    // The smallest: nothing lies below the shift (checked by the main factorization).
    if (below_shift != 0 && !(shift < sorted.front())) return 0;
    const int below_hi = eigenvalues_below(L, M, hi, ordering);
    return below_hi < 0 ? 0 : std::max(0, below_hi - last_start);
  }
  // Nearest σ: two independent factorizations, one per core.
  const double lo = sorted[first_end - 1] + std::min(margin, 0.5 * (sorted[first_end] - sorted[first_end - 1]));
  auto upper = std::async(std::launch::async, [&] { return eigenvalues_below(L, M, hi, ordering); });
  const int below_lo = eigenvalues_below(L, M, lo, ordering);
  const int below_hi = upper.get();
  if (below_lo < 0 || below_hi < 0) return 0;
  return std::max(0, below_hi - below_lo - (last_start - first_end));
}

}  // namespace

double smallest_shift(const SparseMatrix& L, const SparseMatrix* M) {
  const double trace_l = L.diagonal().sum();
  const double trace_m = M ? M->diagonal().sum() : static_cast<double>(L.rows());
  const double scale = (trace_l > 0 && trace_m > 0) ? trace_l / trace_m : 1.0;
  return -1e-8 * scale;
}

EigsResult solve_eigenpairs(const SparseMatrix& L, const SparseMatrix* M, const EigsOptions& options) {
  const int n = static_cast<int>(L.rows());
  if (L.rows() != L.cols())
    throw InputError("L is " + std::to_string(L.rows()) + " x " + std::to_string(L.cols()) + ", not square");
  if (M && (M->rows() != n || M->cols() != n))
    throw InputError("M is " + std::to_string(M->rows()) + " x " + std::to_string(M->cols()) + " but L is " +
                     std::to_string(n) + " x " + std::to_string(n));
  const int k = options.k;
  if (k < 1 || k >= n)
    throw UsageError("k = " + std::to_string(k) + " must be in [1, n - 1] = [1, " + std::to_string(n - 1) + "]");
  int ncv = options.ncv > 0 ? options.ncv : std::min(n, std::max(2 * k + 1, 20));
  if (ncv <= k || ncv > n)
    throw UsageError("ncv = " + std::to_string(ncv) + " must be in [k + 1, n] = [" + std::to_string(k + 1) + ", " +
                     std::to_string(n) + "]");
  if (options.max_iterations < 1) throw UsageError("max_iterations must be positive");
  if (!(options.tolerance >= 0)) throw UsageError("tolerance must be non-negative");

  EigsResult result;
  result.shift = options.sigma ? *options.sigma : smallest_shift(L, M);

  log::Progress progress("eigensolver");
  auto start = Clock::now();
  progress.update("factorizing " + std::to_string(n) + " x " + std::to_string(n));
  const Factorized factorized = factorize(L, M, result.shift, options.factorization, !options.sigma);
  const ShiftedInverse& inverse = *factorized.inverse;
  result.factorization = inverse.name();
  result.eigenvalues_below_shift = factorized.eigenvalues_below_shift;
  result.factorization_seconds = seconds_since(start);

  start = Clock::now();
  double tolerance = options.tolerance;
  LanczosRun run;
  std::vector<int> order(k);
  for (int attempt = 0;; ++attempt) {
    run = run_lanczos(inverse, M, n, k, ncv, tolerance, options.max_iterations, result.shift, progress);
    result.iterations += run.iterations;
    result.operator_applications += run.operator_applications;
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return run.values(a) < run.values(b); });
    if (options.verify == Verification::Never) break;
    std::vector<double> sorted(k);
    for (int i = 0; i < k; ++i) sorted[i] = run.values(order[i]);
    if (options.verify == Verification::Auto && !has_repeated_value(sorted)) break;
    const auto verify_start = Clock::now();
    const int missing = missing_eigenvalues(L, M, sorted, options.sigma, factorized.eigenvalues_below_shift,
                                            result.shift, factorized.ordering);
    result.verification_seconds += seconds_since(verify_start);
    if (missing == 0) break;
    if (attempt == 1)
      throw NumericalError("ARPACK missed " + std::to_string(missing) +
                           " eigenvalue(s) inside the range it returned (Sylvester inertia count), even at machine "
                           "precision with ncv = " + std::to_string(ncv) + "; try a larger --ncv");
    // Copies of repeated eigenvalues emerge from rounding: iterate to machine
    // precision with a larger basis.
    log::info("ARPACK missed " + std::to_string(missing) +
              " repeated eigenvalue(s); solving again at machine precision with a larger basis");
    tolerance = 0;
    ncv = std::min(n, std::max(2 * ncv, k + 40));
  }
  result.ncv = ncv;
  result.converged = run.converged;
  result.iteration_seconds = seconds_since(start) - result.verification_seconds;

  result.eigenvalues.resize(k);
  result.vectors.resize(n, k);
  result.residuals.resize(k);
  for (int i = 0; i < k; ++i) {
    Eigen::VectorXd e = run.vectors.col(order[i]);
    Eigen::Index largest = 0;
    e.cwiseAbs().maxCoeff(&largest);
    if (e(largest) < 0) e = -e;  // the sign is arbitrary; fix it for reproducible files
    const double lambda = run.values(order[i]);
    const Eigen::VectorXd r = M ? Eigen::VectorXd(L * e - lambda * (*M * e)) : Eigen::VectorXd(L * e - lambda * e);
    result.eigenvalues(i) = lambda;
    result.residuals(i) = r.norm() / e.norm();
    result.vectors.col(i) = e;
  }
  progress.done(std::to_string(k) + " eigenpairs, " + std::to_string(result.operator_applications) + " solves");
  return result;
}

}  // namespace ssq::spectral
