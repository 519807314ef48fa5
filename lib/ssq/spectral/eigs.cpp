#include "ssq/spectral/eigs.h"

#include <arpack.h>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numeric>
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

class CholeskyInverse : public ShiftedInverse {
 public:
  // Returns false when A is not positive definite.
  bool factorize(const SparseMatrix& A) {
    llt_.setMode(Eigen::CholmodSupernodalLLt);
    llt_.compute(A);
    return llt_.info() == Eigen::Success;
  }
  void solve(const double* b, double* x) const override {
    Eigen::Map<Eigen::VectorXd>(x, llt_.rows()) = llt_.solve(Eigen::Map<const Eigen::VectorXd>(b, llt_.rows()));
  }
  std::string name() const override { return "cholmod-supernodal-llt"; }

 private:
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> llt_;
};

class LuInverse : public ShiftedInverse {
 public:
  // Returns false when A is singular (or UMFPACK failed otherwise).
  bool factorize(SparseMatrix A) {
    matrix_ = std::move(A);  // UMFPACK's iterative refinement reads A during every solve
    lu_.compute(matrix_);
    return lu_.info() == Eigen::Success;
  }
  void solve(const double* b, double* x) const override {
    Eigen::Map<Eigen::VectorXd>(x, lu_.rows()) = lu_.solve(Eigen::Map<const Eigen::VectorXd>(b, lu_.rows()));
  }
  std::string name() const override { return "umfpack-lu"; }
  int status() const { return lu_.umfpackFactorizeReturncode(); }

 private:
  SparseMatrix matrix_;
  Eigen::UmfPackLU<SparseMatrix> lu_;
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

std::unique_ptr<ShiftedInverse> factorize(const SparseMatrix& L, const SparseMatrix* M, double sigma,
                                          Factorization choice, bool below_spectrum) {
  SparseMatrix A;
  if (M) {
    A = L - sigma * *M;
  } else {
    SparseMatrix identity(L.rows(), L.cols());
    identity.setIdentity();
    A = L - sigma * identity;
  }
  A.makeCompressed();
  const std::string shifted = "L - sigma*" + std::string(M ? "M" : "I") + " (sigma = " + format_number(sigma) + ")";

  if (choice == Factorization::Cholesky || (choice == Factorization::Auto && below_spectrum)) {
    auto llt = std::make_unique<CholeskyInverse>();
    if (llt->factorize(A)) return llt;
    if (choice == Factorization::Cholesky || !below_spectrum)
      throw NumericalError("CHOLMOD: " + shifted + " is not positive definite");
    throw NumericalError("CHOLMOD: " + shifted +
                         " is not positive definite, so L is not positive semi-definite and has no "
                         "well-defined smallest eigenvalues; give --sigma to ask for the eigenvalues nearest a value");
  }
  auto lu = std::make_unique<LuInverse>();
  if (!lu->factorize(std::move(A)))
    throw NumericalError("UMFPACK: " + shifted + " is singular (status " + std::to_string(lu->status()) +
                         "); sigma is an eigenvalue, move it slightly");
  return lu;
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
  const int ncv = options.ncv > 0 ? options.ncv : std::min(n, std::max(2 * k + 1, 20));
  if (ncv <= k || ncv > n)
    throw UsageError("ncv = " + std::to_string(ncv) + " must be in [k + 1, n] = [" + std::to_string(k + 1) + ", " +
                     std::to_string(n) + "]");
  if (options.max_iterations < 1) throw UsageError("max_iterations must be positive");
  if (!(options.tolerance >= 0)) throw UsageError("tolerance must be non-negative");

  EigsResult result;
  result.ncv = ncv;
  result.shift = options.sigma ? *options.sigma : smallest_shift(L, M);
  // A PSD L has its spectrum in [0, ∞): a negative shift is below it.
  const bool below_spectrum = result.shift < 0;

  log::Progress progress("eigensolver");
  auto start = Clock::now();
  progress.update("factorizing " + std::to_string(n) + " x " + std::to_string(n));
  const auto inverse = factorize(L, M, result.shift, options.factorization, below_spectrum);
  result.factorization = inverse->name();
  result.factorization_seconds = seconds_since(start);

  // ARPACK reverse communication (dsaupd, mode 3). Indices in ipntr are
  // 1-based Fortran offsets into workd.
  start = Clock::now();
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
  iparam[2] = options.max_iterations;
  iparam[3] = 1;  // block size
  iparam[6] = 3;  // shift-invert
  a_int ido = 0;
  a_int info = 1;  // resid holds the start vector
  int solves = 0;
  for (;;) {
    dsaupd_c(&ido, bmat, n, which, k, options.tolerance, resid.data(), ncv, basis.data(), n, iparam, ipntr,
             workd.data(), workl.data(), lworkl, &info);
    if (ido == 99) break;
    const double* x = &workd[ipntr[0] - 1];
    double* y = &workd[ipntr[1] - 1];
    if (ido == -1 || ido == 1) {
      if (!M) {
        inverse->solve(x, y);
      } else if (ido == 1) {
        inverse->solve(&workd[ipntr[2] - 1], y);  // B·x is already at ipntr(3)
      } else {
        Eigen::Map<Eigen::VectorXd>(mass_times_x.data(), n) = *M * Eigen::Map<const Eigen::VectorXd>(x, n);
        inverse->solve(mass_times_x.data(), y);
      }
      ++solves;
      progress.update(std::to_string(solves) + " solves, restart " + std::to_string(iparam[2]));
    } else if (ido == 2) {
      Eigen::Map<Eigen::VectorXd>(y, n) = *M * Eigen::Map<const Eigen::VectorXd>(x, n);
    } else {
      throw NumericalError("ARPACK dsaupd asked for an unsupported operation (ido = " + std::to_string(ido) + ")");
    }
  }
  result.iterations = iparam[2];
  result.converged = iparam[4];
  result.operator_applications = iparam[8];
  if (info < 0 || info == 3 || (info == 1 && iparam[4] < k))
    throw NumericalError("ARPACK dsaupd failed (info = " + std::to_string(info) + "): " + arpack_message(info) +
                         "; " + std::to_string(iparam[4]) + " of " + std::to_string(k) + " eigenpairs converged after " +
                         std::to_string(iparam[2]) + " restarts");

  std::vector<a_int> select(ncv);
  std::vector<double> values(k);
  Eigen::MatrixXd vectors(n, k);
  a_int eupd_info = 0;
  dseupd_c(1, "A", select.data(), values.data(), vectors.data(), n, result.shift, bmat, n, which, k,
           options.tolerance, resid.data(), ncv, basis.data(), n, iparam, ipntr, workd.data(), workl.data(), lworkl,
           &eupd_info);
  if (eupd_info != 0)
    throw NumericalError("ARPACK dseupd failed (info = " + std::to_string(eupd_info) + "): " +
                         arpack_message(eupd_info));
  if (iparam[4] < k)
    throw NumericalError("ARPACK: only " + std::to_string(iparam[4]) + " of " + std::to_string(k) +
                         " Ritz values converged");
  result.iteration_seconds = seconds_since(start);

  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  result.eigenvalues.resize(k);
  result.vectors.resize(n, k);
  result.residuals.resize(k);
  for (int i = 0; i < k; ++i) {
    Eigen::VectorXd e = vectors.col(order[i]);
    Eigen::Index largest = 0;
    e.cwiseAbs().maxCoeff(&largest);
    if (e(largest) < 0) e = -e;  // the sign is arbitrary; fix it for reproducible files
    const double lambda = values[order[i]];
    const Eigen::VectorXd r = M ? Eigen::VectorXd(L * e - lambda * (*M * e)) : Eigen::VectorXd(L * e - lambda * e);
    result.eigenvalues(i) = lambda;
    result.residuals(i) = r.norm() / e.norm();
    result.vectors.col(i) = e;
  }
  progress.done(std::to_string(k) + " eigenpairs, " + std::to_string(result.operator_applications) + " solves");
  return result;
}

}  // namespace ssq::spectral
