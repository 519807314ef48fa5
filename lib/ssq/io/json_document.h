#pragma once
// The suite's JSON documents. Each starts with "format": "ssq-<kind>",
// "version": <major>, "generator": {...}, and is validated on read against
// schemas/ssq-<kind>.v<major>.schema.json (compiled into the library).
#include <nlohmann/json.hpp>
#include <string>

namespace ssq::io {

using Json = nlohmann::json;

// The header every document starts with; `parameters` records the options used.
Json document_header(const std::string& kind, int version, const std::string& tool, const Json& parameters);

// Parses, checks format/version and validates against the schema of that
// kind and version. \throw InputError "<file>: ..." (not JSON, wrong kind,
// unsupported version, schema violation with its JSON pointer).
Json read_document(const std::string& path, const std::string& kind);
Json parse_document(const std::string& bytes, const std::string& source, const std::string& kind);

// Validates `document` against the embedded schema of its kind/version.
// \throw InputError "<source>: <pointer>: <problem>".
void validate_document(const Json& document, const std::string& source, const std::string& kind);

// Serialises compactly (numbers round-trip exactly) and writes atomically.
void write_document(const std::string& path, const Json& document);

}  // namespace ssq::io
