#include <catch2/catch.hpp>
#include <random>

#include "ssq/mesh/generate.h"
#include "ssq/quality/surface_samples.h"
#include "ssq/quality/triangle_bvh.h"

using namespace ssq;

namespace {

std::vector<quality::Triangle> triangles_of(const mesh::TriMesh& m) {
  std::vector<quality::Triangle> out;
  for (int f = 0; f < m.num_faces(); ++f) out.push_back({m.F()(f, 0), m.F()(f, 1), m.F()(f, 2)});
  return out;
}

}  // namespace

TEST_CASE("closest point on a triangle is on it and no farther than any point of it", "[quality]") {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0.5, 1.5, 0.3);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-2, 3);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    const auto closest = quality::closest_point_on_triangle(p, a, b, c);
    INFO("p = " << p.transpose());
    REQUIRE(closest.barycentric.minCoeff() >= -1e-12);
    REQUIRE(closest.barycentric.sum() == Approx(1.0));
    REQUIRE((closest.barycentric[0] * a + closest.barycentric[1] * b + closest.barycentric[2] * c - closest.point)
                .norm() < 1e-12);
    REQUIRE(closest.squared_distance == Approx((p - closest.point).squaredNorm()));
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; i + j <= 20; ++j) {
        const Eigen::Vector3d q = a + (b - a) * (i / 20.0) + (c - a) * (j / 20.0);
        REQUIRE(closest.squared_distance <= (p - q).squaredNorm() + 1e-12);
      }
  }
}

TEST_CASE("a degenerate triangle is measured as its edges", "[quality]") {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(3, 0, 0);
  const auto closest = quality::closest_point_on_triangle(Eigen::Vector3d(2, 1, 0), a, b, c);
  CHECK(closest.squared_distance == Approx(1.0));
  CHECK(closest.point.isApprox(Eigen::Vector3d(2, 0, 0)));
  CHECK(std::isfinite(closest.barycentric.sum()));
}

TEST_CASE("the hierarchy finds the same nearest distance as brute force", "[quality]") {
  const auto sphere = mesh::make_icosphere(3);
  const auto triangles = triangles_of(sphere);
  const quality::TriangleBvh bvh(sphere.V(), triangles);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-1.6, 1.6);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& t : triangles)
      brute = std::min(brute, quality::closest_point_on_triangle(p, sphere.position(t[0]), sphere.position(t[1]),
                                                                 sphere.position(t[2]))
                                  .squared_distance);
    const auto found = bvh.closest_point(p);
    REQUIRE(found.squared_distance == Approx(brute).margin(1e-15));
    const auto& t = triangles[found.triangle];
    REQUIRE(quality::closest_point_on_triangle(p, sphere.position(t[0]), sphere.position(t[1]), sphere.position(t[2]))
                .squared_distance == Approx(found.squared_distance).margin(1e-15));
  }
}

TEST_CASE("face samples are area-uniform, exact in number and deterministic", "[quality]") {
  mesh::Vertices V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 3, 0;
  // Areas 0.5 and 1.5: the second triangle gets three quarters of the samples.
  const std::vector<quality::Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
  CHECK(quality::total_area(V, triangles) == Approx(2.0));
  const auto samples = quality::sample_triangles(V, triangles, 1001);
  REQUIRE(samples.size() == 1001);
  const long in_second = std::count_if(samples.begin(), samples.end(), [](const auto& s) { return s.triangle == 1; });
  CHECK(std::abs(in_second - 751) <= 1);
  for (const auto& s : samples) {
    const auto& t = triangles[s.triangle];
    const auto c = quality::closest_point_on_triangle(s.point, V.row(t[0]).transpose(), V.row(t[1]).transpose(),
                                                      V.row(t[2]).transpose());
    REQUIRE(c.squared_distance < 1e-24);
  }
  // The first sample of a triangle is its centroid.
  CHECK(samples.front().point.isApprox(Eigen::Vector3d(2.0 / 3, 1.0 / 3, 0)));
  // Uniform within a triangle: the mean of many samples is the centroid.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& s : samples)
    if (s.triangle == 1) mean += s.point;
  mean /= static_cast<double>(in_second);
  CHECK((mean - Eigen::Vector3d(1.0 / 3, 4.0 / 3, 0)).norm() < 0.01);
  const auto again = quality::sample_triangles(V, triangles, 1001);
  for (std::size_t i = 0; i < samples.size(); ++i) REQUIRE(again[i].point == samples[i].point);
}
