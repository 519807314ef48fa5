#include "ssq/spectral/laplacian_input.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include "ssq/util/errors.h"

namespace ssq::spectral {
namespace {

std::string metadata_value(const io::MatrixFile& file, const std::string& key) {
  auto it = file.metadata.find(key);
  return it == file.metadata.end() ? "" : it->second;
}

// A "symmetric" Matrix Market file stores one triangle, so only "general" ones need checking.
bool declared_symmetric(const std::string& bytes) {
  std::string banner = bytes.substr(0, bytes.find('\n'));
  std::transform(banner.begin(), banner.end(), banner.begin(), [](unsigned char c) { return std::tolower(c); });
  return banner.find(" symmetric") != std::string::npos;
}

// Symmetric up to rounding: the files of ssq-laplace are symmetric by
// construction, but a "general" file from elsewhere may not be.
void require_symmetric(const io::SparseMatrix& A, const std::string& name) {
  const io::SparseMatrix difference = A - io::SparseMatrix(A.transpose());
  double largest = 0, asymmetry = 0;
  for (int c = 0; c < A.outerSize(); ++c)
    for (io::SparseMatrix::InnerIterator it(A, c); it; ++it) largest = std::max(largest, std::abs(it.value()));
  for (int c = 0; c < difference.outerSize(); ++c)
    for (io::SparseMatrix::InnerIterator it(difference, c); it; ++it)
      asymmetry = std::max(asymmetry, std::abs(it.value()));
  if (asymmetry > 1e-12 * largest)
    throw InputError(name + ": matrix is not symmetric (largest |A - A^T| entry " + std::to_string(asymmetry) +
                     " against largest |A| entry " + std::to_string(largest) + ")");
}

void require_square(const io::SparseMatrix& A, const std::string& name) {
  if (A.rows() != A.cols())
    throw InputError(name + ": matrix is " + std::to_string(A.rows()) + " x " + std::to_string(A.cols()) +
                     ", not square");
  if (A.rows() < 2)
    throw InputError(name + ": matrix is " + std::to_string(A.rows()) + " x " + std::to_string(A.rows()) +
                     "; a Laplacian needs at least 2 vertices");
}

// One matrix of the pair: parsed, square and symmetric.
io::MatrixFile parse_square_symmetric(const std::string& bytes, const std::string& name) {
  io::MatrixFile file = io::parse_matrix_market(bytes, name);
  require_square(file.matrix, name);
  if (!declared_symmetric(bytes)) require_symmetric(file.matrix, name);
  return file;
}

}  // namespace

LaplacianInput parse_laplacian_input(const std::string& stiffness_bytes, const std::string& stiffness_name,
                                     const std::optional<std::string>& mass_bytes, const std::string& mass_name) {
  LaplacianInput input;
  input.stiffness = parse_square_symmetric(stiffness_bytes, stiffness_name);
  if (metadata_value(input.stiffness, "kind") == "mass")
    throw InputError(stiffness_name + ": is a mass matrix (%ssq kind=mass); give the stiffness matrix first and the "
                                      "mass with --mass");
  input.fingerprint = metadata_value(input.stiffness, "fingerprint");
  if (!mass_bytes) return input;

  io::MatrixFile mass = parse_square_symmetric(*mass_bytes, mass_name);
  const Eigen::Index n = input.stiffness.matrix.rows();
  if (mass.matrix.rows() != n)
    throw InputError(mass_name + ": mass matrix is " + std::to_string(mass.matrix.rows()) + " x " +
                     std::to_string(mass.matrix.cols()) + " but " + stiffness_name + " is " + std::to_string(n) +
                     " x " + std::to_string(n));
  if (metadata_value(mass, "kind") == "stiffness")
    throw InputError(mass_name + ": is a stiffness matrix (%ssq kind=stiffness), not a mass matrix");
  const std::string mass_fingerprint = metadata_value(mass, "fingerprint");
  if (!input.fingerprint.empty() && !mass_fingerprint.empty() && input.fingerprint != mass_fingerprint)
    throw InputError(mass_name + ": made from another mesh than " + stiffness_name + " (fingerprint " +
                     mass_fingerprint + ", but " + stiffness_name + " has " + input.fingerprint + ")");
  const Eigen::VectorXd diagonal = mass.matrix.diagonal();
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(diagonal(i) > 0))
      throw InputError(mass_name + ": mass matrix has a non-positive diagonal entry " + std::to_string(diagonal(i)) +
                       " at row " + std::to_string(i + 1));
  input.mass = std::move(mass);
  return input;
}

}  // namespace ssq::spectral
