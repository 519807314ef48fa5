#include <catch2/catch.hpp>

#include "ssq/io/json_document.h"
#include "ssq/pipeline/quadrangulate.h"

using ssq::pipeline::QuadrangulateReport;

namespace {
QuadrangulateReport surface_report() {
  QuadrangulateReport report;
  report.target_faces = 288;
  report.target_patches = 5;
  report.density = 8;
  report.grid_density = 7;
  report.choice = {{"vector", 3}, {"kind", "dual"}};
  report.work_folder = "/tmp/work";
  report.stages.push_back({"quality of the result", {"ssq-quality", "in.obj", "quads.obj"}, 0.5, 1024});
  report.valid = true;
  return report;
}
}  // namespace

TEST_CASE("pipeline.json: the record matches its schema, with and without a raised target", "[pipeline]") {
  QuadrangulateReport report = surface_report();
  ssq::io::Json document = ssq::pipeline::to_json(report);
  REQUIRE_NOTHROW(ssq::io::validate_document(document, "pipeline.json", "pipeline"));
  CHECK_FALSE(document.contains("target_raised_from"));

  report.raised_from = 144;
  document = ssq::pipeline::to_json(report);
  REQUIRE_NOTHROW(ssq::io::validate_document(document, "pipeline.json", "pipeline"));
  CHECK(document["target_raised_from"] == 144);
  CHECK(document["target_faces"] == 288);

  // A face target is positive, the raised-from one too.
  document["target_raised_from"] = 0;
  CHECK_THROWS(ssq::io::validate_document(document, "pipeline.json", "pipeline"));
}
