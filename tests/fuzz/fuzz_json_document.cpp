// libFuzzer target: any bytes through the JSON document reader and schema
// validation, as every kind of document the suite reads.
#include <cstdint>
#include <string>

#include "ssq/io/embedded_schemas.h"
#include "ssq/io/json_document.h"
#include "ssq/util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (const auto& schema : ssq::io::embedded_schemas()) {
    // "ssq-<kind>.v<N>.schema.json" → kind
    std::string kind(schema.file_name);
    kind = kind.substr(4, kind.find(".v") - 4);
    try {
      ssq::io::parse_document(bytes, "fuzz", kind);
    } catch (const ssq::InputError&) {
    }
  }
  return 0;
}
