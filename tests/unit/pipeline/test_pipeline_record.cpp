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

TEST_CASE("pipeline.json: the result's figures, and the closing line's warnings", "[pipeline]") {
  using Catch::Matchers::Contains;
  QuadrangulateReport report = surface_report();
  report.figures = {245, 245, 8, 6.5, 0.0123, {1.0, 2.0, 3.0}};
  const ssq::io::Json document = ssq::pipeline::to_json(report);
  REQUIRE_NOTHROW(ssq::io::validate_document(document, "pipeline.json", "pipeline"));
  CHECK(document["result"]["quads"] == 245);
  CHECK(document["result"]["farthest"] == ssq::io::Json::array({1.0, 2.0, 3.0}));
  CHECK(ssq::pipeline::describe(report.figures) ==
        "245 quads, 8 extraordinary vertices, angle sigma 6.50 degrees, Hausdorff 1.230 % of the diagonal");

  // Within 2 % of the diagonal no word; beyond, how far and where.
  CHECK_FALSE(ssq::pipeline::distance_warning(report.figures));
  report.figures.hausdorff = 0.0556;
  const auto far = ssq::pipeline::distance_warning(report.figures);
  REQUIRE(far);
  CHECK_THAT(*far, Contains("up to 5.56 % of the bounding-box diagonal from the input, at (1, 2, 3)"));

  // 245 quads (5 patches of 7 x 7) for 288 asked: 14.9 % fewer, within 15 %.
  CHECK_FALSE(ssq::pipeline::target_warning(report));
  report.target_faces = 300;  // 18 % fewer: 8 x 8 would give 320
  const auto fewer = ssq::pipeline::target_warning(report);
  REQUIRE(fewer);
  CHECK_THAT(*fewer, Contains("245 quads, 18 % fewer than the 300 asked for: the chosen complex's 5 patches give 245 "
                              "quads at 7x7 each, 320 at 8x8"));
  report.target_faces = 200;  // 22 % more: 6 x 6 would give 180
  CHECK_THAT(*ssq::pipeline::target_warning(report), Contains("22 % more than the 200 asked for: the chosen "
                                                              "complex's 5 patches give 245 quads at 7x7 each, 180 at 6x6"));
  report.grid_density = 0;  // an assembly: no one grid to name
  const auto assembly = ssq::pipeline::target_warning(report);
  REQUIRE(assembly);
  CHECK_THAT(*assembly, !Contains("patches"));
}
