#pragma once
// The JSON Schemas of schemas/, compiled in by cmake/EmbedSchemas.cmake.
#include <string>
#include <vector>

namespace ssq::io {

struct EmbeddedSchema {
  const char* file_name;  // e.g. "ssq-eigs.v1.schema.json"
  const char* text;
};

const std::vector<EmbeddedSchema>& embedded_schemas();

}  // namespace ssq::io
