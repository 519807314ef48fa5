#include "ssq/io/value_list.h"

#include <algorithm>
#include <cmath>

#include "ssq/io/file.h"
#include "ssq/io/text_format.h"
#include "ssq/util/errors.h"

namespace ssq::io {

std::vector<double> read_scalar_file(const std::string& path, std::size_t expected_count) {
  const std::string bytes = read_file(path);
  const std::string source = display_name(path);
  TextScanner in(bytes, source);
  std::vector<double> values;
  values.reserve(expected_count);
  while (!in.at_end()) {
    if (values.size() == expected_count)
      in.fail("more than the " + std::to_string(expected_count) + " values expected (one per vertex)");
    double x = in.real("scalar value");
    if (!std::isfinite(x)) in.fail("non-finite value");
    values.push_back(x);
  }
  if (values.size() != expected_count)
    throw InputError(source + ": " + std::to_string(values.size()) + " values, but the mesh has " +
                     std::to_string(expected_count) + " vertices");
  return values;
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
