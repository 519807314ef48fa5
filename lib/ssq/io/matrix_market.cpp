#include "ssq/io/matrix_market.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "ssq/io/file.h"
#include "ssq/io/text_format.h"
#include "ssq/util/errors.h"

namespace ssq::io {
namespace {

std::string lowercase(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string format_matrix_market(const SparseMatrix& matrix, const std::map<std::string, std::string>& metadata,
                                 bool symmetric) {
  std::string out = std::string("%%MatrixMarket matrix coordinate real ") + (symmetric ? "symmetric" : "general") + "\n";
  for (const auto& [key, value] : metadata) out += "%ssq " + key + "=" + value + "\n";
  std::size_t entries = 0;
  for (int c = 0; c < matrix.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(matrix, c); it; ++it)
      if (!symmetric || it.row() >= it.col()) ++entries;
  out += std::to_string(matrix.rows()) + " " + std::to_string(matrix.cols()) + " " + std::to_string(entries) + "\n";
  out.reserve(out.size() + entries * 32);
  for (int c = 0; c < matrix.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(matrix, c); it; ++it) {
      if (symmetric && it.row() < it.col()) continue;
      out += std::to_string(it.row() + 1);
      out += ' ';
      out += std::to_string(it.col() + 1);
      out += ' ';
      append_shortest(out, it.value());
      out += '\n';
    }
  return out;
}

void write_matrix_market(const std::string& path, const SparseMatrix& matrix,
                         const std::map<std::string, std::string>& metadata, bool symmetric) {
  write_file_atomically(path, format_matrix_market(matrix, metadata, symmetric));
}

MatrixFile parse_matrix_market(const std::string& bytes, const std::string& source) {
  if (bytes.empty()) throw InputError(source + ": empty file");
  TextScanner in(bytes, source, 0);
  if (lowercase(in.word()) != "%%matrixmarket") in.fail("not a Matrix Market file (no %%MatrixMarket banner)");
  const std::string object = lowercase(in.word()), layout = lowercase(in.word()), field = lowercase(in.word()),
                    symmetry = lowercase(in.word());
  if (object != "matrix") in.fail("Matrix Market object '" + object + "' is not 'matrix'");
  if (layout != "coordinate") in.fail("only sparse 'coordinate' Matrix Market files are read, not '" + layout + "'");
  if (field != "real" && field != "integer" && field != "double")
    in.fail("field '" + field + "' is not real or integer");
  if (symmetry != "general" && symmetry != "symmetric") in.fail("symmetry '" + symmetry + "' is not general or symmetric");
  in.skip_line();

  MatrixFile file;
  // Comment and blank lines; ours carry "%ssq key=value" metadata.
  for (;;) {
    const std::size_t p = in.position();
    const std::size_t end = bytes.find('\n', p);
    std::string line = bytes.substr(p, end == std::string::npos ? std::string::npos : end - p);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const bool blank = line.find_first_not_of(" \t") == std::string::npos;
    if (!blank && line[0] != '%') break;
    if (line.rfind("%ssq ", 0) == 0) {
      std::size_t eq = line.find('=');
      if (eq != std::string::npos) file.metadata[line.substr(5, eq - 5)] = line.substr(eq + 1);
    }
    if (end == std::string::npos) break;
    in.skip_line();
  }
  // A sparse matrix allocates an index per column (and per row while assembling) before any entry
  // is read, so the dimensions are bounded, far above any mesh the eigensolver could handle.
  const long long rows = in.integer("row count", 0, kMaxMatrixDimension);
  const long long cols = in.integer("column count", 0, kMaxMatrixDimension);
  const long long nnz = in.integer("entry count", 0);
  // Every entry takes at least 6 bytes ("1 1 0\n"): refuse counts the file cannot hold.
  if (nnz > static_cast<long long>(bytes.size() / 6))
    in.fail("header claims " + std::to_string(nnz) + " entries, more than a file of " + std::to_string(bytes.size()) +
            " bytes can hold");
  const bool symmetric = symmetry == "symmetric";
  if (symmetric && rows != cols) in.fail("a symmetric matrix must be square");
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(symmetric ? 2 * nnz : nnz));
  for (long long k = 0; k < nnz; ++k) {
    const long long i = in.integer("row index", 1, rows), j = in.integer("column index", 1, cols);
    const double value = in.real("matrix value");
    if (!std::isfinite(value)) in.fail("non-finite value at (" + std::to_string(i) + ", " + std::to_string(j) + ")");
    if (symmetric && j > i) in.fail("entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") above the diagonal in a symmetric file");
    triplets.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1), value);
    if (symmetric && i != j) triplets.emplace_back(static_cast<int>(j - 1), static_cast<int>(i - 1), value);
  }
  if (!in.at_end()) in.fail("data after the " + std::to_string(nnz) + " entries the header announced");
  file.matrix.resize(static_cast<int>(rows), static_cast<int>(cols));
  file.matrix.setFromTriplets(triplets.begin(), triplets.end());
  file.matrix.makeCompressed();
  return file;
}

MatrixFile read_matrix_market(const std::string& path) {
  return parse_matrix_market(read_file(path), display_name(path));
}

}  // namespace ssq::io
