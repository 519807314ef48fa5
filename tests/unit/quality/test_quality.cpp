#include <catch2/catch.hpp>
#include <algorithm>

#include "quality/quad_fixtures.h"
#include "test_support.h"
#include "ssq/io/json_document.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/mesh/generate.h"
#include "ssq/quality/quad_quality.h"
#include "ssq/quality/quality_report.h"
#include "ssq/quality/soup_fingerprint.h"

using namespace ssq;

namespace {

quality::QualityOptions few_samples(long samples = 50000) {
  quality::QualityOptions options;
  options.samples = samples;
  return options;
}

}  // namespace

TEST_CASE("a regular quad torus: valence 4, right angles, χ kept, zero distance to itself", "[quality]") {
  const auto torus = test::quad_torus(48, 24);
  const auto input = test::triangulated(torus);
  const auto r = quality::measure_quality(input, torus, few_samples());
  CHECK(r.quad.vertices == 48 * 24);
  CHECK(r.extraordinary_vertices == 0);
  CHECK(r.max_valence == 4);
  REQUIRE(r.valence_histogram.size() == 5);
  CHECK(r.valence_histogram[4] == 48 * 24);
  CHECK(r.quad.other_polygons + r.quad.triangles == 0);
  CHECK(r.quad.euler_characteristic == 0);
  CHECK(r.input.euler_characteristic == 0);
  CHECK(r.input.genus == 1);
  CHECK(r.angle_corners == 4 * 48 * 24);
  CHECK(std::abs(r.angle_mean - 90) < 0.5);
  CHECK(r.angle_sigma < 5);
  CHECK(r.angle_sigma > 0);  // the quads are trapezoids, not squares
  CHECK(r.jacobian_min > 0.9);
  CHECK(r.inverted_corners == 0);
  CHECK(r.flipped_faces == 0);
  CHECK(r.hausdorff < 1e-12);
  CHECK(r.rms < 1e-12);
  CHECK(r.normal_error < 1e-6);
  CHECK(r.input_to_quad.face_samples == 50000);
  CHECK(r.quad_to_input.vertex_samples == 48 * 24);
  CHECK(r.quad_area == Approx(r.input.area));
  CHECK(r.valid());
  CHECK(r.failures().empty());
  CHECK(r.input.fingerprint == mesh::fingerprint(input));
  CHECK(r.quad_fingerprint == quality::soup_fingerprint(torus));
}

TEST_CASE("edge lengths are counted once per undirected edge", "[quality]") {
  const auto cube = test::quad_cube(2);  // every edge has length 1
  const auto r = quality::measure_quality(test::triangulated(cube), cube, few_samples(1000));
  CHECK(r.quad.edges == 48);
  CHECK(r.edge_mean == Approx(1.0));
  CHECK(r.edge_sigma == Approx(0.0).margin(1e-12));
  CHECK(r.angle_mean == Approx(90.0));
  CHECK(r.angle_sigma == Approx(0.0).margin(1e-9));
  // At a cube corner the input normal blends three orthogonal faces equally: J = 1/√3.
  CHECK(r.jacobian_min == Approx(1 / std::sqrt(3.0)));
  CHECK(r.angle_histogram[18] == 4 * 24);  // [90°, 95°)
}

TEST_CASE("a cube has 8 extraordinary valence-3 vertices and is a valid remesh of itself", "[quality]") {
  const auto cube = test::quad_cube(1);
  const auto r = quality::measure_quality(test::triangulated(cube), cube, few_samples(1000));
  CHECK(r.extraordinary_vertices == 8);
  CHECK(r.max_valence == 3);
  CHECK(r.valence_histogram == std::vector<long>{0, 0, 0, 8});
  CHECK(r.quad.euler_characteristic == 2);
  CHECK(r.valid());
  // The plain cube's normals at the corners blend three faces: J = 1/√3 everywhere.
  CHECK(r.jacobian_min == Approx(1 / std::sqrt(3.0)));
  CHECK(r.jacobian_mean == Approx(1 / std::sqrt(3.0)));
}

TEST_CASE("a sphere of radius 1.01 against the unit sphere is 0.01 away", "[quality]") {
  const auto input = mesh::make_icosphere(5, 1.0);
  const auto quad = test::quad_cube(32, 1.01);
  const auto r = quality::measure_quality(input, quad, few_samples(200000));
  const double diagonal = input.bounding_box_diagonal();
  INFO("Hausdorff " << r.hausdorff << ", RMS " << r.rms);
  // The quad faces are chords inside the radius-1.01 sphere and the icosphere's
  // inside the unit sphere: the offset is 0.01 up to the two sagittas (≈ 1e-3).
  CHECK(r.hausdorff / diagonal == Approx(0.01 / diagonal).epsilon(0.05));
  CHECK(r.hausdorff >= 0.01 - 1e-9);
  CHECK(r.rms > 0.0085);
  CHECK(r.rms < 0.0105);
  CHECK(r.quad_to_input.max >= 0.01 - 1e-9);
  CHECK(r.input_to_quad.max <= r.hausdorff);
  CHECK(r.flipped_faces == 0);
  CHECK(r.inverted_corners == 0);
  CHECK(r.checks.topology_preserved);
  CHECK(r.extraordinary_vertices == 8);
  // L2 efficiency: −log(rms / diagonal) / log m.
  CHECK(r.l2_efficiency == Approx(-std::log(r.rms / diagonal) / std::log(r.quad.vertices)));
  CHECK(r.l21_efficiency == Approx(-std::log(r.normal_error) / std::log(r.quad.vertices)));
  CHECK(r.normal_error > 0);
  CHECK(r.normal_error < 0.01);  // faces nearly parallel to the input
  CHECK(r.valid());
}

TEST_CASE("one reversed quad is reported flipped and inverted, by the report and by defective_faces", "[quality]") {
  auto quad = test::quad_cube(8, 1.0);
  const auto input = mesh::make_icosphere(4);
  std::reverse(quad.faces[17].begin(), quad.faces[17].end());
  const auto r = quality::measure_quality(input, quad, few_samples());
  CHECK(r.flipped_faces == 1);
  CHECK(r.inverted_corners == 4);
  CHECK(r.defective_faces == std::vector<int>{17});
  CHECK(quality::defective_faces(quality::SurfaceProjector(input), quad) == r.defective_faces);
  CHECK(r.jacobian_min < 0);
  CHECK(r.quad.inconsistent_edges == 4);
  CHECK_FALSE(r.checks.flip_free);
  CHECK_FALSE(r.checks.oriented);
  CHECK(r.checks.watertight);
  CHECK_FALSE(r.valid());
}

TEST_CASE("a vertex folded over its neighbour: the defective faces are those around it", "[quality]") {
  auto quad = test::quad_cube(8, 1.0);
  const auto input = mesh::make_icosphere(4);
  const int v = quad.faces[27][0], w = quad.faces[27][1];
  const Eigen::Vector3d folded = Eigen::Vector3d(quad.V.row(w)) * 1.6 - Eigen::Vector3d(quad.V.row(v)) * 0.6;
  quad.V.row(v) = folded.normalized().transpose();
  const auto r = quality::measure_quality(input, quad, few_samples());
  REQUIRE(r.inverted_corners > 0);
  CHECK(r.flipped_faces < r.inverted_corners);  // corners invert before whole faces flip
  CHECK(static_cast<long>(r.defective_faces.size()) * 4 >= r.inverted_corners);
  CHECK(std::is_sorted(r.defective_faces.begin(), r.defective_faces.end()));
  for (int f : r.defective_faces)
    CHECK(std::find(quad.faces[f].begin(), quad.faces[f].end(), v) != quad.faces[f].end());
  // The defects alone, as the least-squares offset asks for them, on 1 or 2 threads.
  const quality::SurfaceProjector projector(input);
  CHECK(quality::defective_faces(projector, quad, 1) == r.defective_faces);
  CHECK(quality::defective_faces(projector, quad, 2) == r.defective_faces);
}

TEST_CASE("a quad with a collapsed side is degenerate, though no corner is inverted", "[quality]") {
  // A vertex of a regular torus grid slid along a side to 0.5 % of its
  // length from the next vertex: every corner still turns the right way,
  // but the two quads on that side have a side 200 times shorter than the others.
  auto torus = test::quad_torus(24, 12);
  const auto input = test::triangulated(torus);
  const auto regular = quality::measure_quality(input, torus, few_samples());
  CHECK(regular.degenerate_quads == 0);
  CHECK(regular.side_ratio_min > 0.3);
  CHECK(regular.checks.non_degenerate);
  const int v = torus.faces[40][0], w = torus.faces[40][1];
  torus.V.row(v) = torus.V.row(w) + 0.005 * (torus.V.row(v) - torus.V.row(w));
  const auto r = quality::measure_quality(input, torus, few_samples());
  CHECK(r.inverted_corners == 0);
  CHECK(r.flipped_faces == 0);
  CHECK(r.checks.flip_free);
  CHECK(r.degenerate_quads == 2);
  CHECK(r.side_ratio_min < quality::kDegenerateSideRatio);
  CHECK_FALSE(r.checks.non_degenerate);
  CHECK_FALSE(r.valid());
  REQUIRE(r.defective_faces.size() == 2);
  CHECK(quality::defective_faces(quality::SurfaceProjector(input), torus) == r.defective_faces);
  CHECK(quality::defective_faces(quality::SurfaceProjector(input), test::quad_torus(24, 12)).empty());
  for (int f : r.defective_faces) {
    const auto& face = torus.faces[f];
    CHECK(std::find(face.begin(), face.end(), v) != face.end());
    CHECK(std::find(face.begin(), face.end(), w) != face.end());
  }
  REQUIRE(r.failures().size() == 1);
  CHECK(r.failures()[0].find("2 degenerate quads") == 0);
}

TEST_CASE("a quad mesh with a hole reports boundary edges and is not valid", "[quality]") {
  auto quad = test::quad_cube(8, 1.0);
  const auto input = mesh::make_icosphere(4);
  Eigen::Vector3d hole = Eigen::Vector3d::Zero();
  for (int v : quad.faces[30]) hole += quad.V.row(v).transpose();
  const double edge = (quad.V.row(quad.faces[30][0]) - quad.V.row(quad.faces[30][1])).norm();
  hole = hole.normalized();
  quad.faces.erase(quad.faces.begin() + 30);
  const auto r = quality::measure_quality(input, quad, few_samples());
  CHECK(r.quad.boundary_edges == 4);
  CHECK(r.quad.boundary_loops == 1);
  CHECK(r.boundary_vertices == 4);
  CHECK_FALSE(r.checks.watertight);
  CHECK_FALSE(r.checks.topology_preserved);
  CHECK(r.checks.all_quads);
  CHECK_FALSE(r.valid());
  const auto failures = r.failures();
  REQUIRE(failures.size() == 2);
  CHECK(failures[0] == "4 boundary edges");
  // The hole is farther from the input than the faces around it.
  CHECK(r.input_to_quad.max > r.quad_to_input.max);
  // ... and the input point furthest from the quads is in it.
  CHECK((r.input_to_quad.farthest - hole).norm() < 0.5 * edge);
}

TEST_CASE("non-quad faces are reported", "[quality]") {
  auto quad = test::quad_cube(4, 1.0);
  auto face = quad.faces[5];
  quad.faces[5] = {face[0], face[1], face[2]};
  quad.faces.push_back({face[0], face[2], face[3]});
  const auto r = quality::measure_quality(mesh::make_icosphere(3), quad, few_samples(10000));
  CHECK(r.quad.triangles == 2);
  CHECK(r.angle_corners == 4 * (r.quad.faces - 2));
  CHECK_FALSE(r.checks.all_quads);
  CHECK(r.checks.watertight);
  CHECK(r.checks.topology_preserved);
  CHECK(r.failures() == std::vector<std::string>{"2 faces are not quads"});
}

TEST_CASE("the report is deterministic, thread-independent and matches its schema", "[quality]") {
  const auto torus = test::quad_torus(20, 10);
  const auto input = mesh::make_torus(30, 16);
  quality::QualityOptions one = few_samples(30000), two = few_samples(30000);
  one.threads = 1;
  two.threads = 2;
  const io::Json parameters = {{"samples", 30000}};
  const auto first = quality::report_document(quality::measure_quality(input, torus, one), "in.obj", "q.obj", parameters);
  const auto second = quality::report_document(quality::measure_quality(input, torus, two), "in.obj", "q.obj", parameters);
  CHECK(first.dump() == second.dump());
  CHECK_NOTHROW(io::validate_document(first, "report", "quality"));
  CHECK(first["valid"] == true);
  CHECK(first["angles"]["histogram"].size() == 36);

  // A report with exact coincidence (efficiencies may be null) is valid against the schema too.
  const auto flat = test::quad_cube(2);
  const auto exact = quality::report_document(quality::measure_quality(test::triangulated(flat), flat, few_samples(100)),
                                              "in.obj", "q.obj", parameters);
  CHECK_NOTHROW(io::validate_document(exact, "report", "quality"));

  const std::string text = quality::format_report_text(quality::measure_quality(input, torus, one), "in.obj", "q.obj");
  CHECK(text.find("verdict      valid") != std::string::npos);
}

TEST_CASE("a triangle mesh against itself: distance 0, no flips, only the non-quads fail", "[quality]") {
  std::vector<std::string> paths = {test::test_data("spot.obj")};
  for (const char* name : {"fandisk.obj", "rocker_arm.obj"})
    if (!test::shared_mesh(name).empty()) paths.push_back(test::shared_mesh(name));
  for (const auto& path : paths) {
    INFO(path);
    const auto soup = io::read_polygon_soup(path);
    const auto input = mesh::prepare_mesh(soup, path);
    const auto r = quality::measure_quality(input, soup, few_samples(100000));
    CHECK(r.hausdorff / r.input.bbox_diagonal < 1e-12);
    CHECK(r.flipped_faces == 0);
    CHECK(r.checks.topology_preserved);
    CHECK(r.checks.manifold);
    CHECK(r.checks.oriented);
    CHECK(r.failures() == std::vector<std::string>{std::to_string(soup.faces.size()) + " faces are not quads"});
  }
}
