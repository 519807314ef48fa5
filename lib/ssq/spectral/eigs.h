#pragma once
// A few eigenpairs of the Laplacian (§3): L e = λ M e (generalized, M the
// lumped mass) or L e = λ e (the paper's standard problem), by ARPACK's
// implicitly restarted Lanczos (dsaupd/dseupd) in shift-invert mode 3 with
// one sparse factorization of L − σM.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <string>

namespace ssq::spectral {

using SparseMatrix = Eigen::SparseMatrix<double>;

enum class Factorization {
  Auto,      // Ldlt, falling back to LU when its backward error exceeds 1e-10 or it hits a zero pivot
  Ldlt,      // CHOLMOD simplicial LDLᵀ without pivoting: fastest here (reference BLAS), gives the
             // inertia of L − σM, but may be unstable for an interior σ
  Cholesky,  // CHOLMOD supernodal LLᵀ; needs L − σM positive definite
  LU,        // UMFPACK with partial pivoting; any non-singular L − σM
};

enum class Verification { Auto, Always, Never };

struct EigsOptions {
  int k = 0;                    // number of eigenpairs wanted
  std::optional<double> sigma;  // none: the k smallest; set: the k nearest sigma (Eq. 4)
  int max_iterations = 1000;    // ARPACK restarts (iparam(3))
  double tolerance = 1e-10;     // ARPACK's relative accuracy of the Ritz values; 0 = machine precision
  int ncv = 0;                  // Lanczos basis size; 0 = min(n, max(2k + 1, 20))
  Factorization factorization = Factorization::Auto;
  // Count the eigenvalues inside the returned range by Sylvester's law of
  // inertia (one or two extra LDLᵀ factorizations) and solve again at
  // machine precision with a larger basis when ARPACK missed copies of a
  // repeated eigenvalue, which Lanczos finds only through rounding.
  // Auto counts only when the eigenvalues found include a repeated one
  // (relative gap below 1e-8): the mark of an exactly symmetric mesh, the
  // only case where copies go missing; generic meshes have simple spectra.
  Verification verify = Verification::Auto;
};

struct EigsResult {
  Eigen::VectorXd eigenvalues;  // ascending
  Eigen::MatrixXd vectors;      // n × k, column i pairs with eigenvalues(i); M-orthonormal
                                // (orthonormal for the standard problem); largest |entry| positive
  Eigen::VectorXd residuals;    // ‖L e − λ M e‖₂ / ‖e‖₂ per pair (M = I for the standard problem)
  double shift = 0;             // the σ that was factorized
  std::string factorization;    // "cholmod-simplicial-ldlt", "cholmod-supernodal-llt" or "umfpack-lu"
  int eigenvalues_below_shift = -1;  // inertia of L − σM from LDLᵀ (Sylvester); -1 when not known
  int ncv = 0;                    // of the final run
  int iterations = 0;             // ARPACK restarts taken (over all runs)
  int operator_applications = 0;  // solves with L − σM
  int converged = 0;              // Ritz values that met the tolerance (≥ k)
  double factorization_seconds = 0;
  double iteration_seconds = 0;
  double verification_seconds = 0;  // the inertia counts of verify_count
};

// The shift used for the k smallest: L is singular on a closed surface (L·1 = 0),
// so σ = 0 cannot be factorized; σ = −1e-8 · trace(L) / trace(M) sits just
// below the spectrum at the scale of the matrices (trace(L)/trace(M) is the
// mean diagonal ratio, of the order of the largest eigenvalue), keeping
// L − σM positive definite with a condition number near 1e8.
// \pre L and M square of the same size; M null means the identity.
double smallest_shift(const SparseMatrix& L, const SparseMatrix* M);

// \pre L symmetric positive semi-definite (for the smallest), M symmetric
//      positive definite when given, 0 < k < n.
// \throw UsageError for k or ncv out of range, InputError for matrices of the
//        wrong shape, NumericalError (with ARPACK's info code) when the
//        factorization fails or fewer than k Ritz values converge, and, for
//        the smallest, when L − σM is not positive definite (L not PSD).
EigsResult solve_eigenpairs(const SparseMatrix& L, const SparseMatrix* M, const EigsOptions& options);

}  // namespace ssq::spectral
