#include "ssq/io/value_list.h"

#include <algorithm>
#include <cmath>

#include "ssq/io/file.h"
#include "ssq/io/text_format.h"
#include "ssq/util/errors.h"

namespace ssq::io {

namespace {

// `expected_count` rows of `columns` finite numbers, row after row.
std::vector<double> read_rows(const std::string& path, std::size_t expected_count, std::size_t columns,
                              const char* what, const char* rows_name) {
  const std::string bytes = read_file(path);
  const std::string source = display_name(path);
  TextScanner in(bytes, source);
  std::vector<double> values;
  values.reserve(expected_count * columns);
  while (!in.at_end()) {
    if (values.size() == expected_count * columns)
      in.fail("more than the " + std::to_string(expected_count) + " " + rows_name + " expected (one per vertex)");
    double x = in.real(what);
    if (!std::isfinite(x)) in.fail("non-finite value");
    values.push_back(x);
  }
  if (values.size() % columns != 0)
    throw InputError(source + ": the last of its " + rows_name + " has " + std::to_string(values.size() % columns) +
                     " of " + std::to_string(columns) + " numbers");
  if (values.size() != expected_count * columns)
    throw InputError(source + ": " + std::to_string(values.size() / columns) + " " + rows_name +
                     ", but the mesh has " + std::to_string(expected_count) + " vertices");
  return values;
}

}  // namespace

std::vector<double> read_scalar_file(const std::string& path, std::size_t expected_count) {
  return read_rows(path, expected_count, 1, "scalar value", "values");
}

Eigen::MatrixX3d read_vector_file(const std::string& path, std::size_t expected_count) {
  const std::vector<double> values = read_rows(path, expected_count, 3, "direction coordinate", "directions");
  Eigen::MatrixX3d rows(static_cast<Eigen::Index>(expected_count), 3);
  for (std::size_t i = 0; i < values.size(); ++i) rows(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = values[i];
  return rows;
}

std::vector<int> read_index_file(const std::string& path, int bound) {
  const std::string bytes = read_file(path);
  TextScanner in(bytes, display_name(path));
  std::vector<int> indices;
  while (!in.at_end()) indices.push_back(static_cast<int>(in.integer("vertex index", 0, bound - 1)));
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  return indices;
}

}  // namespace ssq::io
