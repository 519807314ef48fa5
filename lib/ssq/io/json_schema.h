#pragma once
// A validator for the subset of JSON Schema (draft 2020-12) that the suite's
// schemas use: type, enum, const, properties, required,
// additionalProperties (boolean or schema), items (schema), prefixItems,
// minItems, maxItems, minimum, maximum, exclusiveMinimum, minLength, pattern-free
// strings, $ref to "#/$defs/<name>", oneOf, anyOf, allOf.
// Unknown keywords are refused when compiling the schema, so a schema cannot
// silently promise more than is checked.
#include <nlohmann/json.hpp>
#include <string>

namespace ssq::io {

// Returns an empty string when `instance` conforms, else "<json pointer>: <problem>".
std::string schema_violation(const nlohmann::json& schema, const nlohmann::json& instance);

}  // namespace ssq::io
