#pragma once
// Sparse matrices in Matrix Market coordinate format. The suite writes real
// symmetric matrices (lower triangle, 17 significant digits) and keeps its
// metadata in "%ssq key=value" comment lines after the banner, so that other
// readers (scipy.io.mmread, MATLAB) still load the files.
#include <Eigen/SparseCore>
#include <map>
#include <string>

namespace ssq::io {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major

struct MatrixFile {
  SparseMatrix matrix;
  std::map<std::string, std::string> metadata;  // from "%ssq key=value" lines
};

// \pre matrix is symmetric when symmetric is true (only the lower triangle is written).
std::string format_matrix_market(const SparseMatrix& matrix, const std::map<std::string, std::string>& metadata,
                                 bool symmetric = true);
void write_matrix_market(const std::string& path, const SparseMatrix& matrix,
                         const std::map<std::string, std::string>& metadata, bool symmetric = true);

// Largest row or column count read: 2^24, about 16.8 million vertices, beyond what the
// eigensolver's factorization fits in memory on a workstation.
constexpr long long kMaxMatrixDimension = 1ll << 24;

// Reads "coordinate real|integer general|symmetric" files.
// \throw InputError naming the file: bad banner, dimensions above kMaxMatrixDimension, counts that do not fit the file,
// indices out of range, non-finite values, truncated data.
MatrixFile read_matrix_market(const std::string& path);
MatrixFile parse_matrix_market(const std::string& bytes, const std::string& source);

}  // namespace ssq::io
