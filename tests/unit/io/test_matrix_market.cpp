#include <catch2/catch.hpp>

#include "ssq/io/matrix_market.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/generate.h"
#include "ssq/util/errors.h"

using namespace ssq;

namespace {
std::string refusal(const std::string& bytes) {
  try {
    io::parse_matrix_market(bytes, "m.mtx");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("Matrix Market round-trips a Laplacian exactly, with metadata", "[io]") {
  auto L = laplacian::stiffness_matrix(mesh::make_icosphere(2));
  auto text = io::format_matrix_market(L, {{"kind", "stiffness"}, {"fingerprint", "fnv1a64:0123"}});
  auto file = io::parse_matrix_market(text, "L.mtx");
  CHECK(file.metadata.at("kind") == "stiffness");
  CHECK(file.metadata.at("fingerprint") == "fnv1a64:0123");
  REQUIRE(file.matrix.rows() == L.rows());
  CHECK((file.matrix - L).norm() == 0.0);
  // General layout too.
  auto general = io::parse_matrix_market(io::format_matrix_market(L, {}, false), "G.mtx");
  CHECK((general.matrix - L).norm() == 0.0);
}

TEST_CASE("malformed Matrix Market files are refused", "[io]") {
  CHECK(refusal("").find("empty file") != std::string::npos);
  CHECK(refusal("hello\n").find("no %%MatrixMarket banner") != std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix array real general\n2 2\n1\n2\n3\n4\n").find("coordinate") != std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate complex general\n1 1 1\n1 1 1 0\n").find("complex") !=
        std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate real general\n2 2 3\n1 1 1\n").find("end of file") !=
        std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate real general\n2 2 1\n3 1 1\n").find("row index 3") !=
        std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 2 1\n").find("above the diagonal") !=
        std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 nan\n").find("non-finite") !=
        std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate real general\n1000 1000 99999999999\n1 1 1\n")
            .find("more than a file") != std::string::npos);
  // Found by fuzz_matrix_market: an empty matrix 2^31 - 1 columns wide took gigabytes before any entry was read.
  CHECK(refusal("%%MatrixMarket matrix coordinate real general\n1 2147483647 0\n").find("column count") !=
        std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate real general\n16777217 1 0\n").find("row count") !=
        std::string::npos);
  CHECK(refusal("%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 1\n2 2 2\n").find("data after") !=
        std::string::npos);
}
