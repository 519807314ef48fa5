// The complex type: document round trip, invariant checks that catch broken
// complexes, and the quasi-dual of §4.3.
#include <catch2/catch.hpp>

#include "morse/morse_fixtures.h"
#include "ssq/complex/complex.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/io/json_document.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/util/errors.h"
#include "test_support.h"

using namespace ssq;
using complex::NodeType;

namespace {

complex::Complex torus_complex(const mesh::TriMesh& torus, int column) {
  const Eigen::MatrixXd vectors = test::low_eigenvectors(torus, column + 1);
  return morse::morse_smale_complex(torus, test::column(vectors, column));
}

}  // namespace

TEST_CASE("complex documents round-trip and validate against the schema", "[complex]") {
  const mesh::TriMesh torus = mesh::make_torus(24, 16);
  const complex::Complex c = torus_complex(torus, 7);
  const io::Json doc = complex::to_json(c, io::document_header("complex", 1, "test", io::Json::object()));
  REQUIRE_NOTHROW(io::validate_document(doc, "doc", "complex"));
  const complex::Complex back = complex::from_json(io::parse_document(doc.dump(), "doc", "complex"), "doc");
  REQUIRE(back.nodes.size() == c.nodes.size());
  REQUIRE(back.arcs.size() == c.arcs.size());
  REQUIRE(back.patches.size() == c.patches.size());
  REQUIRE(back.vertex_patch == c.vertex_patch);
  for (std::size_t a = 0; a < c.arcs.size(); ++a) REQUIRE(back.arcs[a].path == c.arcs[a].path);
  REQUIRE_NOTHROW(complex::validate_complex(torus, back));
  // A truncated document is not JSON.
  const std::string text = doc.dump();
  REQUIRE_THROWS_AS(io::parse_document(text.substr(0, text.size() / 2), "doc", "complex"), InputError);
}

TEST_CASE("arcs have a patch on each side and corners go round every node", "[complex]") {
  const mesh::TriMesh torus = mesh::make_torus(40, 40);
  const complex::Complex c = torus_complex(torus, 15);
  const auto sides = complex::arc_patches(c);
  for (const auto& s : sides) {
    REQUIRE(s[0] >= 0);
    REQUIRE(s[1] >= 0);
  }
  const auto corners = complex::corners_around_nodes(c);
  const std::vector<int> valence = c.node_valences();
  for (std::size_t n = 0; n < c.nodes.size(); ++n) {
    REQUIRE(static_cast<int>(corners[n].size()) == valence[n]);
    // Consecutive corners share an arc: the one arriving in the first leaves from the next.
    for (std::size_t i = 0; i < corners[n].size(); ++i) {
      const auto& a = corners[n][i];
      const auto& b = corners[n][(i + 1) % corners[n].size()];
      REQUIRE(c.patches[a.patch].arcs[(a.k + 3) % 4] == c.patches[b.patch].arcs[b.k]);
    }
  }
}

TEST_CASE("validate_complex catches broken complexes", "[complex]") {
  const mesh::TriMesh torus = mesh::make_torus(24, 16);
  const complex::Complex good = torus_complex(torus, 7);
  REQUIRE_NOTHROW(complex::validate_complex(torus, good));
  {
    auto c = good;  // a path that jumps
    c.arcs[0].path.insert(c.arcs[0].path.begin() + 1, c.arcs[5].path.back());
    REQUIRE_THROWS_AS(complex::validate_complex(torus, c), InputError);
  }
  {
    auto c = good;  // reversed patch orientation
    std::reverse(c.patches[0].nodes.begin(), c.patches[0].nodes.end());
    REQUIRE_THROWS_AS(complex::validate_complex(torus, c), InputError);
  }
  {
    auto c = good;  // a patch dropped
    c.patches.pop_back();
    REQUIRE_THROWS_AS(complex::validate_complex(torus, c), InputError);
  }
  {
    auto c = good;  // a node vertex owned by a patch
    c.vertex_patch[c.nodes[0].vertex] = 0;
    REQUIRE_THROWS_AS(complex::validate_complex(torus, c), InputError);
  }
  {
    auto c = good;  // a saddle relabelled: Euler formula fails
    for (auto& n : c.nodes)
      if (n.type == NodeType::Saddle) {
        n.type = NodeType::Max;
        break;
      }
    REQUIRE_THROWS_AS(complex::validate_complex(torus, c), InputError);
  }
  {
    auto c = good;  // two patch sides swapped
    std::swap(c.patches[0].arcs[0], c.patches[0].arcs[1]);
    REQUIRE_THROWS_AS(complex::validate_complex(torus, c), InputError);
  }
}

TEST_CASE("quasi-dual of the torus eigenfunctions 8 and 16", "[complex]") {
  const mesh::TriMesh torus = mesh::make_torus(40, 40);
  const Eigen::MatrixXd vectors = test::low_eigenvectors(torus, 17);
  for (int paper_index : {8, 16}) {
    const complex::Complex primal = morse::morse_smale_complex(torus, test::column(vectors, paper_index - 1));
    const complex::Complex dual = complex::quasi_dual_complex(torus, primal);
    REQUIRE(dual.kind == complex::ComplexKind::Dual);
    REQUIRE(dual.patches.size() == static_cast<std::size_t>(primal.counts().saddle));
    REQUIRE(dual.arcs.size() == primal.patches.size());
    REQUIRE(dual.counts().saddle == 0);
    for (int valence : dual.node_valences()) REQUIRE(valence == 4);
    REQUIRE(test::ownership_violations(torus, dual) == 0);
  }
}

TEST_CASE("quasi-duals are valid for every eigenvector of closed surfaces", "[complex][slow]") {
  std::vector<mesh::TriMesh> meshes = {mesh::make_icosphere(3), mesh::make_genus_surface(2, 5),
                                       mesh::make_genus_surface(3, 5)};
  for (const char* name : {"eight.obj", "3holes.obj"})
    if (!test::shared_mesh(name).empty()) meshes.push_back(io::load_mesh(test::shared_mesh(name)));
  for (const auto& m : meshes) {
    const Eigen::MatrixXd vectors = test::low_eigenvectors(m, 81);
    for (int i = 1; i <= 80; ++i) {
      INFO("vertices " << m.num_vertices() << ", eigenvector " << i);
      const complex::Complex primal = morse::morse_smale_complex(m, test::column(vectors, i));
      const complex::Complex dual = complex::quasi_dual_complex(m, primal);
      REQUIRE(dual.counts().min + dual.counts().max - static_cast<int>(dual.patches.size()) == m.euler_characteristic());
      REQUIRE(test::ownership_violations(m, dual) == 0);
    }
  }
}

TEST_CASE("patches run counter-clockwise seen from outside", "[complex]") {
  // Walking a patch's boundary in its corner order, the patch is on the left:
  // the vertex opposite each boundary edge in the triangle on its left belongs
  // to the patch, and the one in the triangle on its right to the neighbour.
  const mesh::TriMesh torus = mesh::make_torus(40, 40);
  const Eigen::MatrixXd vectors = test::low_eigenvectors(torus, 17);
  const complex::Complex primal = morse::morse_smale_complex(torus, test::column(vectors, 15));
  const complex::Complex dual = complex::quasi_dual_complex(torus, primal);
  for (const complex::Complex* c : {&primal, &dual}) {
    int left = 0, right = 0;
    for (int p = 0; p < static_cast<int>(c->patches.size()); ++p) {
      const auto& patch = c->patches[p];
      for (int k = 0; k < 4; ++k) {
        std::vector<int> path = c->arcs[patch.arcs[k]].path;
        if (c->arcs[patch.arcs[k]].nodes[0] != patch.nodes[k]) std::reverse(path.begin(), path.end());
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
          for (int h : torus.outgoing_halfedges(path[i]))
            if (torus.head(h) == path[i + 1]) {
              left += c->vertex_patch[torus.opposite(h)] == p;
              right += c->vertex_patch[torus.opposite(torus.twin(h))] == p;
            }
      }
    }
    INFO("patch on the left " << left << " times, on the right " << right << " times");
    REQUIRE(left > 10 * right);
  }
}
