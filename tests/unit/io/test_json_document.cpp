#include <catch2/catch.hpp>
#include <fstream>

#include "ssq/io/file.h"
#include "ssq/io/json_document.h"
#include "ssq/io/json_schema.h"
#include "ssq/util/errors.h"

using namespace ssq;
using io::Json;

TEST_CASE("the schema validator checks the keywords our schemas use", "[io]") {
  const Json schema = Json::parse(R"({
    "$defs": {"count": {"type": "integer", "minimum": 0}},
    "type": "object", "required": ["a", "b"], "additionalProperties": false,
    "properties": {
      "a": {"$ref": "#/$defs/count"},
      "b": {"type": "array", "items": {"enum": ["x", "y"]}, "minItems": 1, "maxItems": 2},
      "c": {"oneOf": [{"type": "string", "minLength": 2}, {"type": "null"}]},
      "d": {"type": "array", "prefixItems": [{"type": "number"}, {"const": "k"}]},
      "e": {"type": "number", "exclusiveMinimum": 0}
    }})");
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 3, "b": ["x"], "c": "ok", "d": [1.5, "k"], "e": 1})")) == "");
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 3})")) == "/: missing required member \"b\"");
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": -1, "b": ["x"]})")).find("/a: -1 is below") == 0);
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 1.5, "b": ["x"]})")).find("/a: expected integer") == 0);
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 1, "b": ["z"]})")).find("/b/0:") == 0);
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 1, "b": []})")).find("fewer than 1") != std::string::npos);
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 1, "b": ["x"], "zz": 0})")) == "/zz: unknown member");
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 1, "b": ["x"], "c": "s"})")).find("/c:") == 0);
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 1, "b": ["x"], "d": [1, "j"]})")).find("/d/1:") == 0);
  CHECK(io::schema_violation(schema, Json::parse(R"({"a": 1, "b": ["x"], "e": 0})")).find("/e:") == 0);
  CHECK(io::schema_violation(Json::parse(R"({"pattern": "x"})"), Json(1)).find("unsupported keyword") !=
        std::string::npos);
}

TEST_CASE("documents name their kind and version", "[io]") {
  CHECK_THROWS_WITH(io::parse_document("", "e.json", "eigs"), Catch::Contains("e.json: empty file"));
  CHECK_THROWS_WITH(io::parse_document("{\"format\": ", "e.json", "eigs"), Catch::Contains("not valid JSON"));
  CHECK_THROWS_WITH(io::parse_document("[1,2]", "e.json", "eigs"), Catch::Contains("not a JSON object"));
  CHECK_THROWS_WITH(io::parse_document(R"({"format": "ssq-complex", "version": 1})", "e.json", "eigs"),
                    Catch::Contains("is a ssq-complex document, but ssq-eigs is expected"));
  CHECK_THROWS_WITH(io::parse_document(R"({"format": "ssq-eigs", "version": 99})", "e.json", "eigs"),
                    Catch::Contains("version 99 is not supported"));
  CHECK_THROWS_AS(io::parse_document(R"({"format": "ssq-eigs"})", "e.json", "eigs"), InputError);
}

TEST_CASE("atomic outputs appear whole or not at all", "[io]") {
  const std::string path = "ssq_atomic_test.txt";
  std::remove(path.c_str());
  {
    io::AtomicOutput out(path);
    out.stream() << "partial";
    // destroyed without commit, as when an exception unwinds
  }
  CHECK(!std::ifstream(path).good());
  {
    io::AtomicOutput out(path);
    out.stream() << "whole";
    out.commit();
  }
  CHECK(io::read_file(path) == "whole");
  std::remove(path.c_str());
  CHECK_THROWS_AS(io::write_file_atomically("/nonexistent-dir/x.txt", "x"), IoError);
}
