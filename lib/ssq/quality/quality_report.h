#pragma once
// A QualityReport as the ssq-quality JSON document (schemas/ssq-quality.v1.schema.json)
// and as the plain-text table printed by default.
#include <string>

#include "ssq/io/json_document.h"
#include "ssq/quality/quad_quality.h"

namespace ssq::quality {

// The complete "ssq-quality" version 1 document; undefined figures are null.
// `parameters` goes into generator.parameters.
io::Json report_document(const QualityReport& report, const std::string& input_source,
                         const std::string& quad_source, const io::Json& parameters);

// A few aligned lines per group, ending with the verdict ("valid" or the failed checks).
std::string format_report_text(const QualityReport& report, const std::string& input_source,
                               const std::string& quad_source);

}  // namespace ssq::quality
