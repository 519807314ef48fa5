#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "quality/quad_fixtures.h"
#include "ssq/mesh/generate.h"
#include "ssq/quality/quad_quality.h"
#include "ssq/quality/surface_projector.h"
#include "ssq/remesh/offset_fit.h"
#include "ssq/remesh/smooth_on_surface.h"

using namespace ssq;

namespace {

// Corners whose scaled Jacobian against the sphere's exact normal is ≤ 0.
int inverted_on_sphere(const mesh::PolygonSoup& quads) {
  int count = 0;
  for (const auto& f : quads.faces)
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = quads.V.row(f[k]);
      const Eigen::Vector3d e1 = Eigen::Vector3d(quads.V.row(f[(k + 1) % 4])) - p;
      const Eigen::Vector3d e2 = Eigen::Vector3d(quads.V.row(f[(k + 3) % 4])) - p;
      count += e1.cross(e2).dot(p.normalized()) <= 0;
    }
  return count;
}

// smooth_on_surface on one thread, checked to move the vertices exactly as on 3.
remesh::SmoothingResult smooth_as_on_3_threads(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps) {
  mesh::PolygonSoup in_parallel = quads;
  const remesh::SmoothingResult result = remesh::smooth_on_surface(surface, quads, sweeps);
  remesh::smooth_on_surface(surface, in_parallel, sweeps, 3);
  CHECK(in_parallel.V == quads.V);
  return result;
}

}  // namespace

TEST_CASE("smoothing on the surface repairs inverted corners and keeps vertices on it", "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup quads = test::quad_cube(8, 1.0);
  const auto faces = quads.faces;
  // Fold one grid vertex over its neighbour: the quads around it get reflex and inverted corners.
  const int v = quads.faces[27][0], w = quads.faces[27][1];
  const Eigen::Vector3d folded = Eigen::Vector3d(quads.V.row(w)) * 1.6 - Eigen::Vector3d(quads.V.row(v)) * 0.6;
  quads.V.row(v) = folded.normalized().transpose();
  REQUIRE(inverted_on_sphere(quads) > 0);
  const remesh::SmoothingResult result = smooth_as_on_3_threads(sphere, quads, 10);
  CHECK(result.defects_before > 0);
  CHECK(result.defects_after == 0);
  CHECK(inverted_on_sphere(quads) == 0);
  CHECK(quads.faces == faces);  // connectivity untouched
  for (int i = 0; i < quads.V.rows(); ++i) {
    // On the icosphere's triangles: between its inscribed radius and 1.
    CHECK(quads.V.row(i).norm() <= 1.0 + 1e-9);
    CHECK(quads.V.row(i).norm() >= 0.995);
  }
}

TEST_CASE("smoothing untangles a block of the grid turned half round, which single vertex moves leave tangled",
          "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup quads = test::quad_cube(16, 1.0);
  // The vertices within two quads of c, turned by 180° about c: inside, the
  // quads keep their orientation, but each vertex of the block's rim is
  // joined to the far side of the ring around it. Moving one vertex at a
  // time leaves 21 inverted corners (measured): only the block moved as a
  // whole comes undone.
  const Eigen::Vector3d c = Eigen::Vector3d(1, 0.1, 0.05).normalized();
  const Eigen::Vector3d u = Eigen::Vector3d::UnitY(), w = c.cross(u).normalized();
  const double reach = 2.2 * (2.0 / 16);  // near a face centre a quad is about 2/16 wide
  const quality::SurfaceProjector projector(sphere);
  int turned = 0;
  for (int v = 0; v < quads.V.rows(); ++v) {
    const Eigen::Vector3d p = quads.V.row(v).transpose(), d = p - c;
    if (std::abs(d.dot(u)) >= reach || std::abs(d.dot(w)) >= reach || d.dot(c) < -0.5) continue;
    quads.V.row(v) = projector.closest_point(c - d).point.transpose();
    ++turned;
  }
  REQUIRE(turned >= 16);
  const int inverted = inverted_on_sphere(quads);
  REQUIRE(inverted >= 20);
  const auto faces = quads.faces;
  const remesh::SmoothingResult result = smooth_as_on_3_threads(sphere, quads, 30);
  CHECK(result.defects_before >= inverted);
  CHECK(result.defects_after == 0);
  CHECK(inverted_on_sphere(quads) == 0);
  CHECK(quads.faces == faces);
  const quality::QualityReport report = quality::measure_quality(sphere, quads);
  CHECK(report.inverted_corners == 0);
  CHECK(report.flipped_faces == 0);
}

TEST_CASE("smoothing leaves a quad mesh without inverted corners as it is", "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  mesh::PolygonSoup quads = test::quad_cube(6, 1.0);
  const mesh::Vertices before = quads.V;
  const remesh::SmoothingResult result = remesh::smooth_on_surface(sphere, quads, 10);
  CHECK(result.defects_before == 0);
  CHECK(result.moves == 0);
  CHECK(quads.V == before);
}

namespace {

// A cube sphere whose vertices are pushed along the sphere by a fixed
// pseudo-random tangential offset of up to a third of its shortest edge: sheared quads,
// none inverted, all on the icosphere.
mesh::PolygonSoup jittered_cube_sphere(const mesh::TriMesh& sphere, int n) {
  mesh::PolygonSoup quads = test::quad_cube(n, 1.0);
  const quality::SurfaceProjector projector(sphere);
  // Each vertex's shortest edge.
  std::vector<double> shortest(quads.V.rows(), 1e9);
  for (const auto& f : quads.faces)
    for (int k = 0; k < 4; ++k) {
      const double length = (quads.V.row(f[k]) - quads.V.row(f[(k + 1) % 4])).norm();
      shortest[f[k]] = std::min(shortest[f[k]], length);
      shortest[f[(k + 1) % 4]] = std::min(shortest[f[(k + 1) % 4]], length);
    }
  const mesh::Vertices regular = quads.V;
  for (int v = 0; v < quads.V.rows(); ++v) {
    const double edge = shortest[v];
    const Eigen::Vector3d p = regular.row(v).transpose();
    const Eigen::Vector3d u = p.unitOrthogonal(), w = p.cross(u).normalized();
    const double a = std::sin(12.9898 * v) * 43758.5453, b = std::sin(78.233 * v) * 12345.6789;
    const double da = a - std::floor(a) - 0.5, db = b - std::floor(b) - 0.5;
    quads.V.row(v) = projector.closest_point(p + (2.0 / 3.0) * edge * (da * u + db * w)).point.transpose();
  }
  return quads;
}

// ssq-quality's report on quads lying on surface, which must have no
// inverted corner and no flipped face to start with.
quality::QualityReport measure_valid(const mesh::TriMesh& surface, const mesh::PolygonSoup& quads) {
  const quality::QualityReport report = quality::measure_quality(surface, quads);
  REQUIRE(report.inverted_corners == 0);
  REQUIRE(report.flipped_faces == 0);
  return report;
}

// `sphere` (centred at the origin) with a narrow Gaussian bump at each unit
// direction of `tops`: radius 1 + height · Σ exp(−|p − top|² / spread).
mesh::TriMesh with_bumps(const mesh::TriMesh& sphere, const std::vector<Eigen::Vector3d>& tops, double height,
                         double spread) {
  mesh::Vertices bumped = sphere.V();
  for (int i = 0; i < bumped.rows(); ++i) {
    const Eigen::Vector3d p = bumped.row(i).transpose();
    double lift = 1;
    for (const Eigen::Vector3d& top : tops) lift += height * std::exp(-(p - top).squaredNorm() / spread);
    bumped.row(i) = (p * lift).transpose();
  }
  return mesh::TriMesh(bumped, sphere.F());
}

// Every vertex of `quads` moved to its closest point on `surface`.
void lay_on(const mesh::TriMesh& surface, mesh::PolygonSoup& quads) {
  const quality::SurfaceProjector projector(surface);
  for (int v = 0; v < quads.V.rows(); ++v)
    quads.V.row(v) = projector.closest_point(Eigen::Vector3d(quads.V.row(v).transpose())).point.transpose();
}

// The cube sphere with the edges at `centre` stretched: each neighbour of it
// moved along the sphere to `factor` times its distance, as the harmonic
// chart puts the first ring round a node of high valence.
mesh::PolygonSoup with_long_spokes(const mesh::TriMesh& sphere, int n, int centre, double factor) {
  mesh::PolygonSoup quads = test::quad_cube(n, 1.0);
  lay_on(sphere, quads);
  const quality::SurfaceProjector projector(sphere);
  const Eigen::Vector3d c = quads.V.row(centre).transpose();
  std::vector<int> ring;
  for (const auto& f : quads.faces)
    for (int k = 0; k < 4; ++k)
      if (f[k] == centre) ring.insert(ring.end(), {f[(k + 1) % 4], f[(k + 3) % 4]});
  std::sort(ring.begin(), ring.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  for (int w : ring) {
    const Eigen::Vector3d p = quads.V.row(w).transpose();
    quads.V.row(w) = projector.closest_point(c + factor * (p - c)).point.transpose();
  }
  return quads;
}

double mean_spoke(const mesh::PolygonSoup& quads, int centre) {
  double sum = 0;
  int count = 0;
  for (const auto& f : quads.faces)
    for (int k = 0; k < 4; ++k)
      if (f[k] == centre) {
        sum += (quads.V.row(f[(k + 1) % 4]) - quads.V.row(centre)).norm();
        ++count;
      }
  return sum / count;  // each spoke twice, once per quad on either side
}

// The vertices of quads at which `valence` quads meet.
std::vector<int> with_valence(const mesh::PolygonSoup& quads, int valence) {
  std::vector<int> count(quads.V.rows(), 0), found;
  for (const auto& f : quads.faces)
    for (int v : f) ++count[v];
  for (int v = 0; v < quads.V.rows(); ++v)
    if (count[v] == valence) found.push_back(v);
  return found;
}

}  // namespace

TEST_CASE("smoothing shortens the long edges at an irregular vertex, and only there", "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  // A cube corner (valence 3) with its edges 1.8 times as long: no corner is
  // inverted, but they are over 1.5 times the edges one ring out.
  const int corner = with_valence(test::quad_cube(8, 1.0), 3).front();
  mesh::PolygonSoup quads = with_long_spokes(sphere, 8, corner, 1.8);
  const double regular = mean_spoke(test::quad_cube(8, 1.0), corner), stretched = mean_spoke(quads, corner);
  REQUIRE(stretched > 1.7 * regular);
  REQUIRE(measure_valid(sphere, quads).extraordinary_vertices == 8);
  const auto faces = quads.faces;
  const remesh::SmoothingResult result = smooth_as_on_3_threads(sphere, quads, 10);
  CHECK(result.moves > 0);
  CHECK(result.defects_after == 0);
  CHECK(quads.faces == faces);
  CHECK(mean_spoke(quads, corner) < 1.3 * regular);
  const quality::QualityReport report = measure_valid(sphere, quads);
  CHECK(report.inverted_corners == 0);
  // The same at a regular vertex (the centre of a cube face, far from the
  // corners) is not a node's first ring: left as it is.
  int regular_vertex = 0;
  quads.V.col(0).maxCoeff(&regular_vertex);
  const std::vector<int> regular_vertices = with_valence(quads, 4);
  REQUIRE(std::find(regular_vertices.begin(), regular_vertices.end(), regular_vertex) != regular_vertices.end());
  mesh::PolygonSoup at_regular = with_long_spokes(sphere, 8, regular_vertex, 1.8);
  const mesh::Vertices before = at_regular.V;
  CHECK(remesh::smooth_on_surface(sphere, at_regular, 10).moves == 0);
  CHECK(at_regular.V == before);
}

TEST_CASE("fairing brings corner angles nearer 90 degrees without moving the quads off the surface", "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup quads = jittered_cube_sphere(sphere, 10);
  const auto faces = quads.faces;
  const quality::QualityReport before = measure_valid(sphere, quads);

  const remesh::FairingResult result = remesh::fair_on_surface(sphere, quads, 10);
  const quality::QualityReport after = quality::measure_quality(sphere, quads);
  INFO("angle sigma " << before.angle_sigma << " -> " << after.angle_sigma << ", Hausdorff " << before.hausdorff
                      << " -> " << after.hausdorff);
  CHECK(result.moves > 0);
  CHECK(result.angle_rms_after < result.angle_rms_before);
  // The jitter's shear is mostly undone; what stays is the cube sphere's own
  // 120° corners at its 8 valence-3 vertices and the cube's distortion.
  CHECK(after.angle_sigma < 0.4 * before.angle_sigma);
  CHECK(std::abs(after.angle_mean - 90) < 1);
  CHECK(after.inverted_corners == 0);
  CHECK(after.flipped_faces == 0);
  CHECK(quads.faces == faces);
  // No further from the sphere than before (up to the measure's sampling).
  CHECK(after.hausdorff <= before.hausdorff * 1.02 + 1e-6);
  for (int i = 0; i < quads.V.rows(); ++i) {
    CHECK(quads.V.row(i).norm() <= 1.0 + 1e-9);
    CHECK(quads.V.row(i).norm() >= 0.995);
  }
}

TEST_CASE("more fairing sweeps by default on small meshes, never fewer than 10, and they lower the energy further",
          "[remesh]") {
  CHECK(remesh::default_fairing_sweeps(500) == 40);
  CHECK(remesh::default_fairing_sweeps(5000) == 40);
  CHECK(remesh::default_fairing_sweeps(10000) == 20);
  CHECK(remesh::default_fairing_sweeps(20000) == 10);
  CHECK(remesh::default_fairing_sweeps(1000000) == 10);
  for (long q = 1000; q < 50000; q += 1000)
    CHECK(remesh::default_fairing_sweeps(q + 1000) <= remesh::default_fairing_sweeps(q));
  // The sweeps past 10 still lower the angle energy on a mesh that has not converged by then.
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup ten = jittered_cube_sphere(sphere, 10), forty = ten;
  const remesh::FairingResult a = remesh::fair_on_surface(sphere, ten, 10);
  const remesh::FairingResult b = remesh::fair_on_surface(sphere, forty, remesh::default_fairing_sweeps(600));
  REQUIRE(a.sweeps == 10);
  CHECK(b.sweeps > 10);
  CHECK(b.angle_rms_after < a.angle_rms_after);
}

TEST_CASE("fairing is deterministic whatever the thread count and stops when no move lowers the angle energy",
          "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  mesh::PolygonSoup first = jittered_cube_sphere(sphere, 6), second = first, third = first;
  const remesh::FairingResult a = remesh::fair_on_surface(sphere, first, 1000);
  const remesh::FairingResult b = remesh::fair_on_surface(sphere, second, 1000);
  const remesh::FairingResult c = remesh::fair_on_surface(sphere, third, 1000, 3);
  CHECK(first.V == second.V);
  CHECK(first.V == third.V);
  CHECK(a.sweeps == b.sweeps);
  CHECK(a.sweeps == c.sweeps);
  CHECK(a.moves == c.moves);
  CHECK(a.sweeps < 1000);  // converged: a sweep moved nothing
  // Faired again, nothing moves.
  const mesh::Vertices faired = first.V;
  const remesh::FairingResult again = remesh::fair_on_surface(sphere, first, 10);
  CHECK(again.moves == 0);
  CHECK(first.V == faired);
}

TEST_CASE("fairing undoes a smooth shear, which no neighbour-averaging move sees", "[remesh]") {
  // A 24 × 12 quad grid on a torus of revolution (whose coordinate lines
  // meet at right angles), each ring of the grid turned about the axis by
  // 0.3 sin v: every quad is sheared like its neighbours, so each vertex
  // already sits near the mean of its neighbours and makes near
  // parallelograms with them; a step down the angle energy's own gradient
  // straightens it.
  const int major = 24, minor = 12;
  const mesh::TriMesh torus = mesh::make_torus(240, 120);
  const quality::SurfaceProjector projector(torus);
  mesh::PolygonSoup quads;
  quads.V.resize(major * minor, 3);
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) {
      const double v = 2 * M_PI * j / minor, u = 2 * M_PI * i / major + 0.3 * std::sin(v);
      const Eigen::Vector3d p((1 + 0.35 * std::cos(v)) * std::cos(u), (1 + 0.35 * std::cos(v)) * std::sin(u), 0.35 * std::sin(v));
      quads.V.row(i * minor + j) = projector.closest_point(p).point.transpose();
    }
  auto id = [&](int i, int j) { return ((i + major) % major) * minor + (j + minor) % minor; };
  for (int i = 0; i < major; ++i)
    for (int j = 0; j < minor; ++j) quads.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  const quality::QualityReport before = measure_valid(torus, quads);
  remesh::fair_on_surface(torus, quads, 10);
  const quality::QualityReport after = quality::measure_quality(torus, quads);
  INFO("angle sigma " << before.angle_sigma << " -> " << after.angle_sigma);
  CHECK(after.angle_sigma < 0.75 * before.angle_sigma);  // neighbour moves alone: 30.2° -> 27.3°
  CHECK(after.inverted_corners == 0);
  CHECK(after.flipped_faces == 0);
}

TEST_CASE("fairing collapses no side of a quad, which the angle energy alone would reward", "[remesh]") {
  // A jittered 10 × 10 cube sphere stretched with its sphere into a 2:1:1
  // ellipsoid: sheared, stretched quads. The right angles are had cheaply by
  // sliding a vertex onto its neighbour, which no corner angle or scaled
  // Jacobian sees: without the side-ratio bound, fairing takes the smallest
  // side ratio from 0.15 to 6e-5 here.
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup quads = jittered_cube_sphere(sphere, 10);
  mesh::Vertices stretched = sphere.V();
  stretched.col(0) *= 2;
  quads.V.col(0) *= 2;
  const mesh::TriMesh ellipsoid(stretched, sphere.F());
  lay_on(ellipsoid, quads);
  const quality::QualityReport before = measure_valid(ellipsoid, quads);
  remesh::finish_on_surface(ellipsoid, quads, {});
  const quality::QualityReport after = quality::measure_quality(ellipsoid, quads);
  INFO("side ratio " << before.side_ratio_min << " -> " << after.side_ratio_min << ", angle sigma "
                     << before.angle_sigma << " -> " << after.angle_sigma);
  CHECK(after.degenerate_quads == 0);
  CHECK(after.side_ratio_min >= std::min(before.side_ratio_min, 0.25) - 1e-12);
  CHECK(after.angle_sigma < before.angle_sigma);
  CHECK(after.valid());
}

TEST_CASE("fitting moves the grid onto a bump it steps over, keeping the quads valid", "[remesh]") {
  // A unit sphere with a narrow bump (height 0.15, width about half a quad
  // edge) centred between the grid vertices of a cube sphere laid on it: the
  // quads span the bump and leave its top a long way from them.
  const mesh::TriMesh round = mesh::make_icosphere(6);
  mesh::PolygonSoup quads = test::quad_cube(8, 1.0);
  const Eigen::Vector3d top = (Eigen::Vector3d(quads.V.row(quads.faces[27][0])) * 0.8 +
                               Eigen::Vector3d(quads.V.row(quads.faces[27][2])) * 0.2).normalized();
  const mesh::TriMesh surface = with_bumps(round, {top}, 0.15, 0.004);
  lay_on(surface, quads);
  const auto faces = quads.faces;
  const quality::QualityReport before = measure_valid(surface, quads);
  mesh::PolygonSoup in_parallel = quads;

  const remesh::FittingResult result = remesh::fit_to_surface(surface, quads, 10);
  CHECK(remesh::fit_to_surface(surface, in_parallel, 10, 3).moves == result.moves);
  CHECK(in_parallel.V == quads.V);
  const quality::QualityReport after = quality::measure_quality(surface, quads);
  INFO("Hausdorff " << before.hausdorff << " -> " << after.hausdorff << ", " << result.moves << " moves");
  CHECK(result.moves > 0);
  CHECK(result.largest_after < result.largest_before);
  CHECK(after.hausdorff < 0.5 * before.hausdorff);
  CHECK(after.inverted_corners == 0);
  CHECK(after.flipped_faces == 0);
  CHECK(quads.faces == faces);

  // On a surface the grid follows, nothing strays: nothing moves.
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup on_sphere = test::quad_cube(8, 1.0);
  const mesh::Vertices placed = on_sphere.V;
  CHECK(remesh::fit_to_surface(sphere, on_sphere, 10).moves == 0);
  CHECK(on_sphere.V == placed);
}

TEST_CASE("fitting pulls a vertex onto the tip of a spike narrower than a quad", "[remesh]") {
  // A unit sphere with a spike (height 0.6, width about a tenth of a quad
  // edge) near a grid vertex of a cube sphere laid on it, like a horn
  // between grid lines: a vertex on the tip stands so steeply over its
  // neighbours that its own corners, seen along the tip's normal, are very
  // narrow, which only the second pass of fitting allows.
  const mesh::TriMesh round = mesh::make_icosphere(6);
  mesh::PolygonSoup quads = test::quad_cube(8, 1.0);
  const Eigen::Vector3d top = (Eigen::Vector3d(quads.V.row(quads.faces[27][0])) * 0.85 +
                               Eigen::Vector3d(quads.V.row(quads.faces[27][2])) * 0.15).normalized();
  const mesh::TriMesh surface = with_bumps(round, {top}, 0.6, 0.0005);
  lay_on(surface, quads);
  const quality::QualityReport before = measure_valid(surface, quads);

  const remesh::FittingResult result = remesh::fit_to_surface(surface, quads, 10);
  const quality::QualityReport after = quality::measure_quality(surface, quads);
  INFO("Hausdorff " << before.hausdorff << " -> " << after.hausdorff << ", " << result.moves << " moves");
  CHECK(after.hausdorff < 0.35 * before.hausdorff);  // the first pass alone: 0.516 -> 0.515
  CHECK(after.inverted_corners == 0);
  CHECK(after.flipped_faces == 0);
}

TEST_CASE("smoothing pulls vertices collapsed onto the tip of a spike back down its sides", "[remesh]") {
  // Three vertices of a quad all on the tip of a spike narrower than a quad
  // (as grid samples of a chart squeezed at a horn tip land): the quad is a
  // segment and its neighbours are inverted.
  const mesh::TriMesh round = mesh::make_icosphere(6);
  mesh::PolygonSoup quads = test::quad_cube(8, 1.0);
  const auto& face = quads.faces[27];
  const Eigen::Vector3d top = Eigen::Vector3d(quads.V.row(face[1])).normalized();
  const mesh::TriMesh surface = with_bumps(round, {top}, 0.6, 0.0005);
  lay_on(surface, quads);
  const quality::SurfaceProjector projector(surface);
  const Eigen::Vector3d tip = projector.closest_point(1.6 * top).point;
  for (int k : {0, 1, 2}) quads.V.row(face[k]) = tip.transpose();
  const quality::QualityReport before = quality::measure_quality(surface, quads);
  REQUIRE(before.inverted_corners > 0);

  const remesh::SmoothingResult result = remesh::smooth_on_surface(surface, quads, 10);
  const quality::QualityReport after = quality::measure_quality(surface, quads);
  CHECK(result.defects_after == 0);
  CHECK(after.inverted_corners == 0);
  CHECK(after.flipped_faces == 0);
}

TEST_CASE("fitting and fairing move a large grid the same way on any thread count", "[remesh]") {
  // A jittered 16 × 16 × 6 cube sphere (1538 vertices: several blocks of the
  // parallel sweeps) over a sphere with a narrow bump under every face of
  // the cube, so that fitting moves vertices in many blocks too.
  const mesh::TriMesh round = mesh::make_icosphere(5);
  std::vector<Eigen::Vector3d> tops = {{1, 0.1, 0.05}, {-1, 0.05, 0.1}, {0.1, 1, 0.05},
                                       {0.05, -1, 0.1}, {0.1, 0.05, 1}, {0.05, 0.1, -1}};
  for (Eigen::Vector3d& top : tops) top.normalize();
  const mesh::TriMesh surface = with_bumps(round, tops, 0.1, 0.001);
  mesh::PolygonSoup serial = jittered_cube_sphere(round, 16);
  lay_on(surface, serial);
  mesh::PolygonSoup parallel = serial;

  const remesh::FittingResult fit_serial = remesh::fit_to_surface(surface, serial, 10, 1);
  const remesh::FittingResult fit_parallel = remesh::fit_to_surface(surface, parallel, 10, 3);
  CHECK(fit_serial.moves > 0);
  CHECK(fit_parallel.moves == fit_serial.moves);
  CHECK(parallel.V == serial.V);

  const remesh::FairingResult fair_serial = remesh::fair_on_surface(surface, serial, 3, 1);
  const remesh::FairingResult fair_parallel = remesh::fair_on_surface(surface, parallel, 3, 3);
  CHECK(fair_serial.moves > 0);
  CHECK(fair_parallel.moves == fair_serial.moves);
  CHECK(fair_parallel.angle_rms_after == fair_serial.angle_rms_after);
  CHECK(parallel.V == serial.V);
}

TEST_CASE("finishing runs repair, fitting, fairing and the offset in that order, a step skipped at 0 sweeps", "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  mesh::PolygonSoup folded = test::quad_cube(8, 1.0);
  const int v = folded.faces[27][0], w = folded.faces[27][1];
  const Eigen::Vector3d p = Eigen::Vector3d(folded.V.row(w)) * 1.6 - Eigen::Vector3d(folded.V.row(v)) * 0.6;
  folded.V.row(v) = p.normalized().transpose();

  mesh::PolygonSoup by_steps = folded;
  remesh::smooth_on_surface(sphere, by_steps, 30, 2);
  remesh::fit_to_surface(sphere, by_steps, 10, 2);
  remesh::fair_on_surface(sphere, by_steps, remesh::default_fairing_sweeps(static_cast<long>(by_steps.faces.size())), 2);
  CHECK(remesh::offset_fit(sphere, by_steps, 3, 2).kept);
  mesh::PolygonSoup finished = folded;
  remesh::finish_on_surface(sphere, finished, remesh::FinishingOptions{30, 10, std::nullopt, 2});
  CHECK(finished.V == by_steps.V);
  CHECK(finished.faces == folded.faces);
  CHECK(inverted_on_sphere(finished) == 0);

  mesh::PolygonSoup repaired_only = folded, repaired = folded;
  remesh::finish_on_surface(sphere, repaired_only, remesh::FinishingOptions{30, 0, 0, 1, 0});
  remesh::smooth_on_surface(sphere, repaired, 30, 1);
  CHECK(repaired_only.V == repaired.V);
  CHECK(repaired_only.V != finished.V);  // fitting and fairing did move it further

  mesh::PolygonSoup untouched = folded;
  remesh::finish_on_surface(sphere, untouched, remesh::FinishingOptions{0, 0, 0, 1, 0});
  CHECK(untouched.V == folded.V);
}
