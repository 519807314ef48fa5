// Morse–Smale complexes (§4.1–4.2): invariants for every eigenvector of
// several closed surfaces, the torus complexes of Fig. 8, noise removal and
// degenerate functions.
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>

#include "morse/morse_fixtures.h"
#include "msc_fuzz_input.h"
#include "ssq/complex/complex.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/discrete_gradient.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/util/errors.h"
#include "test_support.h"

using namespace ssq;
using complex::NodeType;

namespace {

// Beyond validate_complex: every patch is a region cut out by the arcs.
void require_consistent_ownership(const mesh::TriMesh& mesh, const complex::Complex& c) {
  REQUIRE(test::ownership_violations(mesh, c) == 0);
}

void check_all_eigenvectors(const mesh::TriMesh& mesh, int first, int last) {
  const Eigen::MatrixXd vectors = test::low_eigenvectors(mesh, last + 1);
  for (int i = first; i <= last; ++i) {
    INFO("eigenvector " << i);
    const complex::Complex c = morse::morse_smale_complex(mesh, test::column(vectors, i));
    REQUIRE_NOTHROW(complex::validate_complex(mesh, c));
    const auto n = c.counts();
    REQUIRE(n.min + n.max - n.saddle == mesh.euler_characteristic());
    REQUIRE(c.patches.size() == 2u * n.saddle);
    require_consistent_ownership(mesh, c);
    // §4.2: valence-2 extrema are the one configuration no grid samples well
    // (two patches sharing two sides); none is left once there are saddles
    // enough for every extremum to have three arcs (not so for the sphere's
    // first 8 eigenvectors, with one or two saddles).
    if (4 * n.saddle >= 3 * (n.min + n.max)) {
      const std::vector<int> valence = c.node_valences();
      for (std::size_t node = 0; node < c.nodes.size(); ++node)
        if (c.nodes[node].type != NodeType::Saddle) REQUIRE(valence[node] >= 3);
      REQUIRE(c.simplification.low_valence_after == 0);
    }
  }
}

}  // namespace

TEST_CASE("discrete gradient: critical cells satisfy the Euler formula", "[morse]") {
  const mesh::TriMesh mesh = mesh::make_genus_surface(2, 4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> f(mesh.num_vertices());
  for (double& x : f) x = u(rng);
  morse::DiscreteGradient g(mesh, f);
  int c0 = 0, c1 = 0, c2 = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) c0 += g.is_critical_vertex(v);
  for (int e = 0; e < mesh.num_edges(); ++e) c1 += g.is_critical_edge(e);
  for (int t = 0; t < mesh.num_faces(); ++t) c2 += g.is_critical_face(t);
  REQUIRE(c0 - c1 + c2 == mesh.euler_characteristic());
  REQUIRE(c1 > 10);
}

TEST_CASE("torus eigenfunctions 8 and 16 (Fig. 8): all nodes have valence 4", "[morse]") {
  const mesh::TriMesh torus = mesh::make_torus(40, 40);
  const Eigen::MatrixXd vectors = test::low_eigenvectors(torus, 17);
  for (int paper_index : {8, 16}) {
    INFO("eigenfunction " << paper_index);
    // The paper counts from e_1 = constant; column i of the solver is e_{i+1}.
    const complex::Complex c = morse::morse_smale_complex(torus, test::column(vectors, paper_index - 1));
    complex::validate_complex(torus, c);
    for (int valence : c.node_valences()) REQUIRE(valence == 4);
  }
}

TEST_CASE("invariants for every eigenvector of a sphere", "[morse][slow]") {
  check_all_eigenvectors(mesh::make_icosphere(3), 1, 80);
}

TEST_CASE("invariants for every eigenvector of genus-2 and genus-3 surfaces", "[morse][slow]") {
  check_all_eigenvectors(mesh::make_genus_surface(2, 5), 1, 80);
  check_all_eigenvectors(mesh::make_genus_surface(3, 5), 1, 80);
}

TEST_CASE("invariants for every eigenvector of the shared genus-2 and genus-3 meshes", "[morse][slow]") {
  for (const char* name : {"eight.obj", "3holes.obj"}) {
    const std::string path = test::shared_mesh(name);
    if (path.empty()) continue;
    INFO(name);
    check_all_eigenvectors(io::load_mesh(path), 1, 80);
  }
}

TEST_CASE("with split_valence 6, extrema of valence 6 or more are split into parts of valence 4 or more", "[morse]") {
  // Eigenvectors of genus-2 and genus-3 surfaces (handles make high-valence
  // extrema): with the split, fewer extrema of valence >= 6 and fewer corners
  // in excess of 5 at them; every complex stays valid.
  int high_off = 0, high_on = 0, excess_off = 0, excess_on = 0, split_complexes = 0;
  for (int genus : {2, 3}) {
    const mesh::TriMesh mesh = mesh::make_genus_surface(genus, 5);
    const Eigen::MatrixXd vectors = test::low_eigenvectors(mesh, 41);
    for (int i = 1; i <= 40; ++i) {
      morse::MorseSmaleOptions split;
      split.split_valence = 6;
      const complex::Complex a = morse::morse_smale_complex(mesh, test::column(vectors, i));
      const complex::Complex b = morse::morse_smale_complex(mesh, test::column(vectors, i), split);
      REQUIRE_NOTHROW(complex::validate_complex(mesh, b));
      REQUIRE(test::ownership_violations(mesh, b) == 0);
      const auto count = [](const complex::Complex& c, int& high, int& excess) {
        const std::vector<int> valence = c.node_valences();
        for (std::size_t n = 0; n < c.nodes.size(); ++n)
          if (c.nodes[n].type != NodeType::Saddle && valence[n] >= 6) ++high, excess += valence[n] - 5;
      };
      count(a, high_off, excess_off);
      count(b, high_on, excess_on);
      split_complexes += b.simplification.anticancellations > a.simplification.anticancellations;
    }
  }
  INFO("extrema of valence >= 6: " << high_off << " -> " << high_on << ", excess corners " << excess_off << " -> "
                                     << excess_on);
  REQUIRE(high_off > 0);
  REQUIRE(split_complexes > 0);
  REQUIRE(high_on < high_off);
  REQUIRE(excess_on < excess_off);
  morse::MorseSmaleOptions five;
  five.split_valence = 5;  // parts of valence 4 need 6
  REQUIRE_THROWS_AS(morse::morse_smale_complex(mesh::make_icosphere(1), std::vector<double>(42, 0.0), five), UsageError);
}

TEST_CASE("noise is simplified back to the clean critical points", "[morse]") {
  const mesh::TriMesh mesh = mesh::make_icosphere(4);
  const Eigen::MatrixXd vectors = test::low_eigenvectors(mesh, 12);
  const std::vector<double> clean = test::column(vectors, 10);
  const auto [lo, hi] = std::minmax_element(clean.begin(), clean.end());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> noisy = clean;
  for (double& x : noisy) x += 1e-4 * (*hi - *lo) * u(rng);
  const auto a = morse::morse_smale_complex(mesh, clean).counts();
  morse::MorseSmaleOptions fixed;
  const complex::Complex c = morse::morse_smale_complex(mesh, noisy, fixed);
  REQUIRE(c.simplification.before.saddle > a.saddle);
  const auto b = c.counts();
  REQUIRE(b.min == a.min);
  REQUIRE(b.max == a.max);
  REQUIRE(b.saddle == a.saddle);
}

TEST_CASE("degenerate functions give valid complexes", "[morse]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  const mesh::TriMesh torus = mesh::make_torus(16, 12);
  const mesh::TriMesh genus3 = mesh::make_genus_surface(3, 5);
  for (const mesh::TriMesh* m : {&sphere, &torus, &genus3}) {
    const int n = m->num_vertices();
    std::vector<double> constant(n, 1.0), plateaus(n), steps(n), random(n), random_plateaus(n);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    for (int v = 0; v < n; ++v) {
      plateaus[v] = std::round(3 * m->V()(v, 0));
      steps[v] = m->V()(v, 2) > 0 ? 1.0 : 0.0;
      random[v] = u(rng);
      random_plateaus[v] = std::floor(3 * u(rng));  // heavy cancellation: saddles end up between extrema
    }
    for (const auto* f : {&constant, &plateaus, &steps, &random, &random_plateaus}) {
      const complex::Complex c = morse::morse_smale_complex(*m, *f);
      REQUIRE_NOTHROW(complex::validate_complex(*m, c));
      require_consistent_ownership(*m, c);
      morse::MorseSmaleOptions none;
      none.persistence = 0.0;
      none.fix_low_valence = false;
      none.split_valence = 0;
      const complex::Complex raw = morse::morse_smale_complex(*m, *f, none);
      REQUIRE_NOTHROW(complex::validate_complex(*m, raw));
      require_consistent_ownership(*m, raw);
    }
  }
}

TEST_CASE("fields that once failed the fuzzer give valid complexes", "[morse]") {
  // e.g. a saddle edge whose ends and opposite vertices all host extrema.
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SSQ_FUZZ_CORPUS "/msc")) {
    if (entry.path().filename().string().rfind("regression-", 0) != 0) continue;
    INFO(entry.path().string());
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const fuzz::MscInput input = fuzz::decode_msc_input(bytes.data(), bytes.size());
    REQUIRE(input.mesh);
    const complex::Complex primal = morse::morse_smale_complex(*input.mesh, input.values);
    REQUIRE_NOTHROW(complex::validate_complex(*input.mesh, primal));
    require_consistent_ownership(*input.mesh, primal);
    const complex::Complex dual = complex::quasi_dual_complex(*input.mesh, primal);
    REQUIRE_NOTHROW(complex::validate_complex(*input.mesh, dual));
    ++replayed;
  }
  REQUIRE(replayed >= 2);
}

TEST_CASE("bad scalar fields are refused", "[morse]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(1);
  REQUIRE_THROWS_AS(morse::morse_smale_complex(sphere, std::vector<double>(3, 0.0)), InputError);
  std::vector<double> f(sphere.num_vertices(), 0.0);
  f[5] = std::nan("");
  REQUIRE_THROWS_AS(morse::morse_smale_complex(sphere, f), InputError);
}

TEST_CASE("a monkey saddle is split into two simple saddles on its vertex", "[morse]") {
  const mesh::TriMesh torus = mesh::make_torus(24, 24);
  const int centre = 300;
  const std::vector<int> ring = torus.one_ring(centre);
  REQUIRE(ring.size() == 6);
  // Far from the centre a smooth field; around it neighbours alternate above and below: 3 lower chains.
  std::vector<double> f(torus.num_vertices());
  for (int v = 0; v < torus.num_vertices(); ++v) f[v] = 10 + torus.V()(v, 0);
  f[centre] = 0;
  for (int i = 0; i < 6; ++i) f[ring[i]] = i % 2 ? 1.0 : -1.0;
  morse::MorseSmaleOptions raw;
  raw.persistence = 0.0;
  raw.fix_low_valence = false;
  raw.split_valence = 0;
  const complex::Complex c = morse::morse_smale_complex(torus, f, raw);
  REQUIRE_NOTHROW(complex::validate_complex(torus, c));
  int saddles_at_centre = 0;
  for (const auto& n : c.nodes) saddles_at_centre += n.vertex == centre && n.type == NodeType::Saddle;
  REQUIRE(saddles_at_centre == 2);
}
