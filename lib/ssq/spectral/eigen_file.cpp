#include "ssq/spectral/eigen_file.h"

#include <cstdint>
#include <cstring>

#include "ssq/io/file.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/util/errors.h"

namespace ssq::spectral {
namespace {

constexpr const char* kKind = "eigs";
constexpr const char* kBinaryEncoding = "float64-le, one eigenvector after another";

io::Json to_array(const Eigen::VectorXd& values) {
  return io::Json(std::vector<double>(values.data(), values.data() + values.size()));
}

Eigen::VectorXd to_vector(const io::Json& array) {
  Eigen::VectorXd values(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) values(i) = array[i].get<double>();
  return values;
}

bool little_endian_host() {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

void append_little_endian(std::string& out, const double* values, std::size_t count) {
  const std::size_t start = out.size();
  out.resize(start + 8 * count);
  if (little_endian_host()) {
    std::memcpy(&out[start], values, 8 * count);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &values[i], 8);
    for (int b = 0; b < 8; ++b) out[start + 8 * i + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
  }
}

void read_little_endian(const char* bytes, double* values, std::size_t count) {
  if (little_endian_host()) {
    std::memcpy(values, bytes, 8 * count);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t bits = 0;
    for (int b = 0; b < 8; ++b) bits |= std::uint64_t(static_cast<unsigned char>(bytes[8 * i + b])) << (8 * b);
    std::memcpy(&values[i], &bits, 8);
  }
}

io::Json header_document(const EigenFile& eigs) {
  const Eigen::Index k = eigs.eigenvalues.size();
  io::Json gaps = io::Json::array();
  for (Eigen::Index i = 0; i + 1 < k; ++i) gaps.push_back(eigs.eigenvalues(i + 1) - eigs.eigenvalues(i));
  io::Json document = {
      {"format", "ssq-eigs"},
      {"version", 1},
      {"generator", eigs.generator},
      {"mesh_fingerprint", eigs.mesh_fingerprint.empty() ? io::Json(nullptr) : io::Json(eigs.mesh_fingerprint)},
      {"problem", eigs.problem},
      {"which", eigs.which},
      {"sigma", eigs.sigma},
      {"n", eigs.vectors.rows()},
      {"k", k},
      {"eigenvalues", to_array(eigs.eigenvalues)},
      {"residuals", to_array(eigs.residuals)},
      {"eigengaps", gaps},
      {"solver", eigs.solver},
      {"laplacian", eigs.laplacian},
  };
  return document;
}

// Everything but the vectors; n and k are returned for the caller to check
// against the data before anything of that size is allocated.
EigenFile from_document(const io::Json& document, const std::string& source, Eigen::Index& n, Eigen::Index& k) {
  EigenFile eigs;
  const auto& fingerprint = document.at("mesh_fingerprint");
  eigs.mesh_fingerprint = fingerprint.is_null() ? "" : fingerprint.get<std::string>();
  eigs.problem = document.at("problem").get<std::string>();
  eigs.which = document.at("which").get<std::string>();
  eigs.sigma = document.at("sigma").get<double>();
  eigs.eigenvalues = to_vector(document.at("eigenvalues"));
  eigs.residuals = to_vector(document.at("residuals"));
  eigs.generator = document.at("generator");
  eigs.solver = document.at("solver");
  eigs.laplacian = document.at("laplacian");
  n = document.at("n").get<Eigen::Index>();
  k = document.at("k").get<Eigen::Index>();
  if (eigs.eigenvalues.size() != k || eigs.residuals.size() != k)
    throw InputError(source + ": k = " + std::to_string(k) + " but there are " +
                     std::to_string(eigs.eigenvalues.size()) + " eigenvalues and " +
                     std::to_string(eigs.residuals.size()) + " residuals");
  if (static_cast<Eigen::Index>(document.at("eigengaps").size()) != k - 1)
    throw InputError(source + ": " + std::to_string(document.at("eigengaps").size()) + " eigengaps for k = " +
                     std::to_string(k));
  for (Eigen::Index i = 0; i + 1 < k; ++i)
    if (eigs.eigenvalues(i + 1) < eigs.eigenvalues(i))
      throw InputError(source + ": eigenvalues are not in ascending order (at index " + std::to_string(i + 1) + ")");
  return eigs;
}

}  // namespace

std::string format_eigen_file(const EigenFile& eigs, bool binary) {
  const Eigen::Index n = eigs.vectors.rows(), k = eigs.vectors.cols();
  io::Json document = header_document(eigs);
  if (binary) {
    document["vectors"] = {{"encoding", kBinaryEncoding}, {"rows", n}, {"columns", k}, {"bytes", 8 * n * k}};
    std::string out = document.dump() + "\n";
    out.reserve(out.size() + 8 * n * k);
    append_little_endian(out, eigs.vectors.data(), static_cast<std::size_t>(n * k));
    return out;
  }
  io::Json vectors = io::Json::array();
  for (Eigen::Index i = 0; i < k; ++i) vectors.push_back(to_array(eigs.vectors.col(i)));
  document["vectors"] = std::move(vectors);
  return document.dump() + "\n";
}

void write_eigen_file(const std::string& path, const EigenFile& eigs, EigenFileEncoding encoding) {
  bool binary = encoding == EigenFileEncoding::Binary;
  if (encoding == EigenFileEncoding::Auto) binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".bin") == 0;
  io::write_file_atomically(path, format_eigen_file(eigs, binary));
}

EigenFile parse_eigen_file(const std::string& bytes, const std::string& source) {
  // A binary file is recognised by its first line: a JSON object whose
  // "vectors" is a descriptor rather than an array.
  const std::size_t newline = bytes.find('\n');
  if (newline != std::string::npos && newline + 1 < bytes.size()) {
    const io::Json first_line = io::Json::parse(bytes.begin(), bytes.begin() + newline, nullptr, false);
    const auto vectors = first_line.is_object() ? first_line.find("vectors") : first_line.end();
    if (first_line.is_object() && vectors != first_line.end() && vectors->is_object()) {
      io::validate_document(first_line, source, kKind);
      Eigen::Index n = 0, k = 0;
      EigenFile eigs = from_document(first_line, source, n, k);
      if (vectors->at("rows").get<Eigen::Index>() != n || vectors->at("columns").get<Eigen::Index>() != k ||
          vectors->at("bytes").get<Eigen::Index>() != 8 * n * k)
        throw InputError(source + ": the binary block is described as " + vectors->at("rows").dump() + " x " +
                         vectors->at("columns").dump() + " (" + vectors->at("bytes").dump() +
                         " bytes) but the file has n = " + std::to_string(n) + ", k = " + std::to_string(k));
      const std::size_t available = bytes.size() - newline - 1;
      if (available != static_cast<std::size_t>(8 * n * k))
        throw InputError(source + ": binary block has " + std::to_string(available) + " bytes, expected " +
                         std::to_string(8 * n * k) + (available < static_cast<std::size_t>(8 * n * k) ? " (truncated)" : ""));
      eigs.vectors.resize(n, k);
      read_little_endian(bytes.data() + newline + 1, eigs.vectors.data(), static_cast<std::size_t>(n * k));
      if (!eigs.vectors.allFinite()) throw InputError(source + ": eigenvectors contain NaN or infinite values");
      return eigs;
    }
  }
  const io::Json document = io::parse_document(bytes, source, kKind);
  const auto& vectors = document.at("vectors");
  if (!vectors.is_array()) throw InputError(source + ": \"vectors\" is a binary descriptor but no binary block follows");
  Eigen::Index n = 0, k = 0;
  EigenFile eigs = from_document(document, source, n, k);
  if (static_cast<Eigen::Index>(vectors.size()) != k)
    throw InputError(source + ": " + std::to_string(vectors.size()) + " vectors for k = " + std::to_string(k));
  for (Eigen::Index i = 0; i < k; ++i)
    if (static_cast<Eigen::Index>(vectors[i].size()) != n)
      throw InputError(source + ": vectors[" + std::to_string(i) + "] has " + std::to_string(vectors[i].size()) +
                       " values for n = " + std::to_string(n));
  eigs.vectors.resize(n, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto& column = vectors[i];
    for (Eigen::Index j = 0; j < n; ++j) eigs.vectors(j, i) = column[j].get<double>();
  }
  return eigs;
}

EigenFile read_eigen_file(const std::string& path) { return parse_eigen_file(io::read_file(path), io::display_name(path)); }

Eigen::VectorXd eigenvector(const EigenFile& eigs, int index, const std::string& fingerprint, const std::string& file) {
  if (eigs.mesh_fingerprint.empty())
    throw InputError(file + ": does not record which mesh it was made from (no mesh fingerprint)");
  mesh::require_same_mesh(fingerprint, eigs.mesh_fingerprint, file);
  if (index < 0 || index >= eigs.vectors.cols())
    throw InputError(file + ": has eigenvectors 0.." + std::to_string(eigs.vectors.cols() - 1) + ", not " +
                     std::to_string(index));
  return eigs.vectors.col(index);
}

}  // namespace ssq::spectral
