#pragma once
// The eigen file (schemas/ssq-eigs.v1.schema.json): eigenpairs of one mesh.
// Two encodings of the same document:
// - JSON: one object, "vectors" as k arrays of n numbers;
// - binary: the same object on the first line with "vectors" replaced by a
//   descriptor {"encoding", "rows", "columns", "bytes"}, a newline, then k·n
//   little-endian float64 values, eigenvector after eigenvector. It exists
//   because JSON text costs more than the solve itself at 50k+ vertices
//   (see bench/results/eigs.md).
// Numbers round-trip exactly in both.
#include <Eigen/Core>
#include <string>

#include "ssq/io/json_document.h"

namespace ssq::spectral {

struct EigenFile {
  std::string mesh_fingerprint;  // of the mesh the Laplacian was built from; empty when unknown (null in the file)
  std::string problem;           // "generalized" (L e = λ M e) or "standard" (L e = λ e)
  std::string which;             // "smallest" or "nearest"
  double sigma = 0;              // the shift actually used in the factorization
  Eigen::VectorXd eigenvalues;   // ascending
  Eigen::MatrixXd vectors;       // n × k, column i pairs with eigenvalues(i)
  Eigen::VectorXd residuals;     // ‖L e − λ M e‖ / ‖e‖ per pair (M = I for standard)
  io::Json generator;            // "generator" of the document header: tool, ssq_version, parameters
  io::Json solver;               // method, factorization, ncv, tolerance, iterations, operator_applications, converged
  io::Json laplacian;            // {"stiffness": {"file", "metadata"}, "mass": {...} or null}
};

enum class EigenFileEncoding {
  Auto,    // binary when the path ends in ".bin", JSON otherwise
  Json,
  Binary,
};

// Either encoding, recognised from the first line.
// \throw InputError naming the file (schema violation, sizes that disagree,
//        truncated binary block), IoError when unreadable.
EigenFile read_eigen_file(const std::string& path);
EigenFile parse_eigen_file(const std::string& bytes, const std::string& source);

// \pre eigenvalues, residuals and the columns of vectors have the same length k ≥ 1.
void write_eigen_file(const std::string& path, const EigenFile& eigs,
                      EigenFileEncoding encoding = EigenFileEncoding::Auto);
std::string format_eigen_file(const EigenFile& eigs, bool binary);

// Column I of the file as a per-vertex scalar, after checking that the file
// belongs to the mesh with `fingerprint` and I is in range.
// \throw InputError "<file>: ..." otherwise.
Eigen::VectorXd eigenvector(const EigenFile& eigs, int index, const std::string& fingerprint, const std::string& file);

}  // namespace ssq::spectral
