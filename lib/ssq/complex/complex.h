#pragma once
// The quadrangular base complex of §4 (primal Morse–Smale or quasi-dual) as
// stored in an ssq-complex document (schemas/ssq-complex.v1.schema.json).
//
// Geometry lives on the mesh: every node is a mesh vertex, every arc a chain
// of mesh edges from its first node's vertex to its second node's vertex.
// Arcs may share edges (merged separatrices, as the paper allows) but never
// cross. Every patch is a disk with four corners listed counter-clockwise
// with respect to the outward normal; arcs[k] joins nodes[k] and
// nodes[(k+1)%4]. On a closed surface every arc is a side of exactly two
// patch sides, once in each direction.
//
// Vertex ownership: vertex_patch[v] = -1 when v is the vertex of a node,
// otherwise the patch containing v. A vertex lying on one or more arcs is on
// the boundary of several patches; it belongs to the patch that covers the
// largest share of the angle around it (ties: the lowest patch id).
#include <array>
#include <string>
#include <vector>

#include "ssq/io/json_document.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::complex {

enum class NodeType { Min, Max, Saddle };
enum class ComplexKind { Primal, Dual };

const char* to_string(NodeType type);
const char* to_string(ComplexKind kind);

struct Node {
  int vertex = -1;
  NodeType type = NodeType::Min;
  // Simple saddles have multiplicity 1; ssq-msc splits every k-fold saddle into
  // k simple saddles (several nodes may then share a vertex), so 1 everywhere.
  int multiplicity = 1;
};

struct Arc {
  std::array<int, 2> nodes{{-1, -1}};  // primal: [saddle, extremum]; dual: [min, max]
  std::vector<int> path;               // mesh vertices, path.front() = vertex of nodes[0]
};

struct Patch {
  std::array<int, 4> nodes{{-1, -1, -1, -1}};  // counter-clockwise; primal starts at the min
  std::array<int, 4> arcs{{-1, -1, -1, -1}};   // arcs[k] joins nodes[k] and nodes[(k+1)%4]
};

struct CriticalCounts {
  int min = 0, max = 0, saddle = 0;
};

// How topological noise removal (§4.2) was applied.
struct Simplification {
  double threshold = 0;  // persistence threshold, as a fraction of the function's range
  bool automatic = true;
  CriticalCounts before, after;
  int cancellations = 0;
  int anticancellations = 0;
  int low_valence_before = 0;  // extrema of valence ≤ 2 before simplification
  int low_valence_after = 0;   // ... and in the final complex
};

struct Complex {
  ComplexKind kind = ComplexKind::Primal;
  std::string mesh_fingerprint;
  int mesh_vertices = 0;
  io::Json source = io::Json::object();  // {"eigs_file","vector","eigenvalue"} or {"scalar_file"}
  Simplification simplification;
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  std::vector<Patch> patches;
  std::vector<int> vertex_patch;

  CriticalCounts counts() const;
  // Number of arcs incident to each node (an arc joining a node to itself counts twice).
  std::vector<int> node_valences() const;
};

// `p` rotated to start at its minimum corner ([m, s1, M, s2] in a primal
// complex; the first minimum in a dual one). Same patch, same orientation.
Patch starting_at_min(const Complex& c, const Patch& p);

// The two patches beside each arc: [0] uses it from nodes[0] to nodes[1]
// (the patch on its left), [1] the other way (on its right).
// \pre validate_complex holds.
std::vector<std::array<int, 2>> arc_patches(const Complex& complex);

// A patch corner: patch id and corner index k (patches[patch].nodes[k] is the node).
struct Corner {
  int patch = -1, k = -1;
};
// For every node, its patch corners in counter-clockwise order around it
// (seen from outside); their number is the node's valence.
// \pre validate_complex holds.
std::vector<std::vector<Corner>> corners_around_nodes(const Complex& complex);

// Checks every invariant that makes the complex usable by the later stages,
// for a closed mesh of Euler characteristic χ:
//  * nodes reference distinct-type-consistent vertices in range; node vertices
//    are owned by no patch and every other vertex by exactly one patch;
//  * #min + #max − #saddle = χ (saddles counted with multiplicity);
//  * primal: arcs join a saddle and an extremum, patches = 2·#saddle, corners
//    alternate extremum/saddle with one min and one max;
//    dual: no saddle nodes, arcs join a min and a max, corners alternate
//    min/max, patches = #saddle of the primal (so #extrema − #patches = χ);
//  * arc paths are chains of mesh edges between their nodes' vertices;
//  * every arc is used by exactly two patch sides, once in each direction, and
//    the patches around every node close up into a single cycle (a surface).
// \throw InputError "<source>: <what is wrong>" on the first violation.
void validate_complex(const mesh::TriMesh& mesh, const Complex& complex, const std::string& source = "complex");

// The document for `complex`; `header` is io::document_header("complex", 1, ...).
io::Json to_json(const Complex& complex, const io::Json& header);
// \throw InputError "<source>: ..." for a document that does not describe a complex.
Complex from_json(const io::Json& document, const std::string& source);

// Reads and schema-validates a complex document, checks that it was made from
// `mesh` (fingerprint and vertex count) and validates its invariants.
// \throw InputError "<path>: ..." otherwise, IoError when unreadable.
Complex read_complex(const std::string& path, const mesh::TriMesh& mesh);
void write_complex(const std::string& path, const Complex& complex, const io::Json& header);

}  // namespace ssq::complex
