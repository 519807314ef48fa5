#pragma once
// Plain text lists, one value per line ('#' comments allowed): per-vertex
// scalar fields (ssq-msc --scalar, ssq-render --scalar), per-vertex
// directions (ssq-select --align-field) and vertex sets (ssq-laplace
// --feature-vertices).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ssq::io {

// Exactly `expected_count` finite numbers. \throw InputError naming the file otherwise.
std::vector<double> read_scalar_file(const std::string& path, std::size_t expected_count);

// Exactly `expected_count` rows of three finite numbers X Y Z. \throw InputError naming the file otherwise.
Eigen::MatrixX3d read_vector_file(const std::string& path, std::size_t expected_count);

// Vertex indices in [0, bound), 0-based, returned sorted without duplicates.
std::vector<int> read_index_file(const std::string& path, int bound);

}  // namespace ssq::io
