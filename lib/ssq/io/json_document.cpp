#include "ssq/io/json_document.h"

#include <map>
#include <mutex>

#include "ssq/io/embedded_schemas.h"
#include "ssq/io/file.h"
#include "ssq/io/json_schema.h"
#include "ssq/util/errors.h"

namespace ssq::io {
namespace {

// Parsed once; documents may be read from several threads (the driver's candidates).
const Json& schema_for(const std::string& kind, int version, const std::string& source) {
  static std::mutex guard;
  static std::map<std::string, Json> parsed;  // references to its entries stay valid
  const std::lock_guard<std::mutex> lock(guard);
  const std::string name = "ssq-" + kind + ".v" + std::to_string(version) + ".schema.json";
  auto it = parsed.find(name);
  if (it != parsed.end()) return it->second;
  for (const auto& schema : embedded_schemas())
    if (name == schema.file_name) return parsed[name] = Json::parse(schema.text);
  throw InputError(source + ": ssq-" + kind + " version " + std::to_string(version) +
                   " is not supported by this version of ssq");
}

}  // namespace

Json document_header(const std::string& kind, int version, const std::string& tool, const Json& parameters) {
  return Json{{"format", "ssq-" + kind},
              {"version", version},
              {"generator", {{"tool", tool}, {"ssq_version", SSQ_VERSION}, {"parameters", parameters}}}};
}

void validate_document(const Json& document, const std::string& source, const std::string& kind) {
  if (!document.is_object()) throw InputError(source + ": not an ssq-" + kind + " document (not a JSON object)");
  auto format = document.find("format");
  if (format == document.end() || !format->is_string())
    throw InputError(source + ": not an ssq document (no \"format\" member)");
  if (*format != "ssq-" + kind)
    throw InputError(source + ": is a " + format->get<std::string>() + " document, but ssq-" + kind + " is expected");
  auto version = document.find("version");
  if (version == document.end() || !version->is_number_integer())
    throw InputError(source + ": no integer \"version\" member");
  const std::string problem = schema_violation(schema_for(kind, version->get<int>(), source), document);
  if (!problem.empty()) throw InputError(source + ": does not match the ssq-" + kind + " schema: " + problem);
}

Json parse_document(const std::string& bytes, const std::string& source, const std::string& kind) {
  if (bytes.empty()) throw InputError(source + ": empty file");
  Json document;
  try {
    document = Json::parse(bytes);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for numbers like 1e99999
    std::string what = e.what();
    auto colon = what.find("] ");
    throw InputError(source + ": not valid JSON (" + (colon == std::string::npos ? what : what.substr(colon + 2)) + ")");
  }
  validate_document(document, source, kind);
  return document;
}

Json read_document(const std::string& path, const std::string& kind) {
  return parse_document(read_file(path), display_name(path), kind);
}

void write_document(const std::string& path, const Json& document) {
  write_file_atomically(path, document.dump() + "\n");
}

}  // namespace ssq::io
