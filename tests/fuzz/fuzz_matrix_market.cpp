// libFuzzer target: any bytes through the Matrix Market reader.
#include <cstdint>
#include <string>

#include "ssq/io/matrix_market.h"
#include "ssq/util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto file = ssq::io::parse_matrix_market(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    (void)file.matrix.nonZeros();
  } catch (const ssq::InputError&) {
  }
  return 0;
}
