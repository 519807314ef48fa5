#pragma once
// Combinatorics of a polygon mesh that may be anything a remesher can emit:
// mixed polygons, holes, non-manifold or inconsistently oriented pieces.
// Nothing is refused here; every defect is counted.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ssq/mesh/polygon_soup.h"

namespace ssq::quality {

struct PolygonTopology {
  int vertices = 0;               // vertices used by at least one face
  int unreferenced_vertices = 0;  // rows of V no face uses
  int faces = 0;
  int triangles = 0, quads = 0, other_polygons = 0;  // faces by vertex count (other: 5 or more)
  long edges = 0;                 // undirected vertex pairs that are sides of a face
  long boundary_edges = 0;        // edges with one face side
  long nonmanifold_edges = 0;     // edges with three or more face sides
  long inconsistent_edges = 0;    // two-sided edges whose two faces run it in the same direction
  int nonmanifold_vertices = 0;   // vertices whose faces form more than one fan
  int boundary_loops = 0;         // connected components of the boundary edges
  int components = 0;             // connected components of the faces (through shared vertices)
  long euler_characteristic = 0;  // vertices − edges + faces
  // (2·components − χ − boundary loops) / 2 when the mesh is manifold and
  // consistently oriented (the formula holds only then); empty otherwise.
  std::optional<long> genus;

  std::vector<std::array<int, 2>> edge_list;  // (smaller, larger) vertex index, sorted
  std::vector<int> valence;                   // edges per vertex, 0 when unreferenced
  std::vector<char> on_boundary;              // vertex touches a boundary edge
  std::vector<char> referenced;

  bool manifold() const { return nonmanifold_edges == 0 && nonmanifold_vertices == 0; }
  bool oriented() const { return inconsistent_edges == 0; }
};

// \pre every face has at least 3 distinct vertices, each a row of soup.V (see
//      check_polygon_soup).
PolygonTopology analyse_topology(const mesh::PolygonSoup& soup);

// Refuses what cannot be measured: no faces, non-finite coordinates, a face
// with fewer than 3 vertices, an index out of range, a face repeating a vertex.
// \throw InputError "<source>: <problem>" naming the first offending face or vertex.
void check_polygon_soup(const mesh::PolygonSoup& soup, const std::string& source);

}  // namespace ssq::quality
