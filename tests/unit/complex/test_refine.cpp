#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "morse/morse_fixtures.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/complex/refine.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/param/atlas.h"

using namespace ssq;

namespace {

std::vector<std::vector<int>> arc_paths(const complex::Complex& c) {
  std::vector<std::vector<int>> paths;
  for (const auto& a : c.arcs) paths.push_back(a.path);
  return paths;
}

// Arcs per mesh edge (unordered vertex pair).
std::map<std::pair<int, int>, int> edge_use(const complex::Complex& c) {
  std::map<std::pair<int, int>, int> use;
  for (const auto& a : c.arcs)
    for (std::size_t i = 0; i + 1 < a.path.size(); ++i)
      ++use[{std::min(a.path[i], a.path[i + 1]), std::max(a.path[i], a.path[i + 1])}];
  return use;
}

// Splits every merged stretch of c that admits it and checks what an
// anti-cancellation promises; returns the number of splits.
int check_every_split(const mesh::TriMesh& mesh, const complex::Complex& c) {
  const bool primal = c.kind == complex::ComplexKind::Primal;
  const std::vector<int> valence = c.node_valences();
  const int defects = param::Atlas(mesh, c).chart_defects();
  int splits = 0;
  for (const auto& stretch : complex::merged_stretches(c, arc_paths(c))) {
    const auto refined = complex::split_at_branch(mesh, c, stretch);
    if (!refined) continue;
    ++splits;
    // Valid (Euler relation, patches closing around every node, ownership), one
    // extremum (and, primal, one saddle) and 2 (primal) or 1 patch more.
    REQUIRE_NOTHROW(complex::validate_complex(mesh, *refined, "refined"));
    CHECK(refined->nodes.size() == c.nodes.size() + (primal ? 2 : 1));
    CHECK(refined->patches.size() == c.patches.size() + (primal ? 2 : 1));
    // The new extremum sits at the branch point, of the split node's type;
    // the two share the node's arcs plus two new ones, neither below valence 3.
    const int e = static_cast<int>(c.nodes.size());
    CHECK(refined->nodes[e].vertex == stretch.path.back());
    CHECK(refined->nodes[e].type == c.nodes[stretch.node].type);
    const std::vector<int> after = refined->node_valences();
    CHECK(after[stretch.node] + after[e] == valence[stretch.node] + 2);
    CHECK(after[stretch.node] >= 3);
    CHECK(after[e] >= 3);
    // The r arcs moved to the new node no longer run along the stretch: in the
    // primal the new saddle's arc replaces them there, in the quasi-dual none does.
    const int moved = after[e] - 1;
    const auto before_use = edge_use(c), after_use = edge_use(*refined);
    for (std::size_t i = 0; i + 1 < stretch.path.size(); ++i) {
      const std::pair<int, int> edge{std::min(stretch.path[i], stretch.path[i + 1]),
                                     std::max(stretch.path[i], stretch.path[i + 1])};
      const int now = after_use.count(edge) ? after_use.at(edge) : 0;
      CHECK(now == before_use.at(edge) - moved + (primal ? 1 : 0));
    }
    // The refined complex charts as well as the one it came from.
    CHECK(param::Atlas(mesh, *refined).chart_defects() <= defects);
  }
  return splits;
}

}  // namespace

TEST_CASE("anti-cancellation splits merged stretches of primal and quasi-dual complexes", "[complex]") {
  int primal_splits = 0, dual_splits = 0;
  for (int genus : {0, 2}) {
    const auto mesh = genus == 0 ? mesh::make_icosphere(4) : mesh::make_genus_surface(genus, 10);
    const auto vectors = test::low_eigenvectors(mesh, 24);
    for (int column : {12, 17, 23}) {
      const auto primal = morse::morse_smale_complex(mesh, test::column(vectors, column));
      primal_splits += check_every_split(mesh, primal);
      dual_splits += check_every_split(mesh, complex::quasi_dual_complex(mesh, primal));
    }
  }
  // The fixtures do have stretches to split (else the checks above prove nothing).
  CHECK(primal_splits > 0);
  CHECK(dual_splits > 0);
}

TEST_CASE("stretches that cannot be split are refused", "[complex]") {
  const auto mesh = mesh::make_icosphere(4);
  const auto vectors = test::low_eigenvectors(mesh, 16);
  const auto c = morse::morse_smale_complex(mesh, test::column(vectors, 12));
  const auto stretches = complex::merged_stretches(c, arc_paths(c));
  REQUIRE_FALSE(stretches.empty());
  for (const auto& stretch : stretches) {
    // Too short: a single shared edge leaves no room for a new saddle.
    complex::MergedStretch one_edge{stretch.node, {stretch.path[0], stretch.path[1]}};
    CHECK_FALSE(complex::split_at_branch(mesh, c, one_edge));
    // Not starting at the node's vertex.
    complex::MergedStretch shifted{stretch.node, std::vector<int>(stretch.path.begin() + 1, stretch.path.end())};
    CHECK_FALSE(complex::split_at_branch(mesh, c, shifted));
  }
}
