#include "ssq/complex/complex.h"

#include <algorithm>
#include <map>

#include "ssq/io/file.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/util/errors.h"

namespace ssq::complex {

const char* to_string(NodeType type) {
  switch (type) {
    case NodeType::Min: return "min";
    case NodeType::Max: return "max";
    case NodeType::Saddle: return "saddle";
  }
  return "?";
}

const char* to_string(ComplexKind kind) { return kind == ComplexKind::Primal ? "primal" : "dual"; }

CriticalCounts Complex::counts() const {
  CriticalCounts c;
  for (const Node& n : nodes) {
    if (n.type == NodeType::Min) ++c.min;
    else if (n.type == NodeType::Max) ++c.max;
    else c.saddle += n.multiplicity;
  }
  return c;
}

std::vector<int> Complex::node_valences() const {
  std::vector<int> valence(nodes.size(), 0);
  for (const Arc& a : arcs)
    for (int n : a.nodes)
      if (n >= 0 && n < static_cast<int>(nodes.size())) ++valence[n];
  return valence;
}

namespace {

bool is_extremum(NodeType t) { return t != NodeType::Saddle; }

bool adjacent(const mesh::TriMesh& mesh, int a, int b) {
  for (int h : mesh.outgoing_halfedges(a))
    if (mesh.head(h) == b) return true;
  return false;
}

}  // namespace

void validate_complex(const mesh::TriMesh& mesh, const Complex& c, const std::string& source) {
  auto fail = [&](const std::string& what) { throw InputError(source + ": invalid complex: " + what); };
  const int nv = mesh.num_vertices();
  const int nn = static_cast<int>(c.nodes.size());
  const int na = static_cast<int>(c.arcs.size());
  const int np = static_cast<int>(c.patches.size());
  const bool primal = c.kind == ComplexKind::Primal;
  if (!mesh.is_closed()) fail("the mesh has a boundary; complexes are defined on closed meshes");
  if (c.mesh_vertices != nv)
    fail("made for " + std::to_string(c.mesh_vertices) + " vertices, the mesh has " + std::to_string(nv));
  if (static_cast<int>(c.vertex_patch.size()) != nv)
    fail("vertex_patch has " + std::to_string(c.vertex_patch.size()) + " entries for " + std::to_string(nv) + " vertices");

  // Nodes.
  std::vector<char> is_node_vertex(nv, 0);
  std::vector<int> type_at_vertex(nv, -1);
  for (int i = 0; i < nn; ++i) {
    const Node& n = c.nodes[i];
    const std::string name = "node " + std::to_string(i);
    if (n.vertex < 0 || n.vertex >= nv) fail(name + " references vertex " + std::to_string(n.vertex) + " outside the mesh");
    if (n.multiplicity < 1) fail(name + " has multiplicity " + std::to_string(n.multiplicity));
    if (!primal && n.type == NodeType::Saddle) fail(name + " is a saddle, but a dual complex has only extrema as nodes");
    if (n.type != NodeType::Saddle && n.multiplicity != 1) fail(name + ": an extremum has multiplicity 1");
    if (primal && n.type == NodeType::Saddle && n.multiplicity != 1)
      fail(name + ": saddles of a primal complex must be simple (multi-saddles are split)");
    // Several simple saddles may share the vertex of a split multi-saddle; nothing else may share.
    const int t = static_cast<int>(n.type);
    if (type_at_vertex[n.vertex] >= 0 && (type_at_vertex[n.vertex] != t || n.type != NodeType::Saddle))
      fail(name + " shares vertex " + std::to_string(n.vertex) + " with another node");
    type_at_vertex[n.vertex] = t;
    is_node_vertex[n.vertex] = 1;
  }
  const CriticalCounts counts = c.counts();
  const int chi = mesh.euler_characteristic();
  if (primal) {
    if (counts.min + counts.max - counts.saddle != chi)
      fail("#min + #max - #saddle = " + std::to_string(counts.min) + " + " + std::to_string(counts.max) + " - " +
           std::to_string(counts.saddle) + " != Euler characteristic " + std::to_string(chi));
    if (np != 2 * counts.saddle)
      fail(std::to_string(np) + " patches, but 2 x #saddle = " + std::to_string(2 * counts.saddle));
    if (na != 4 * counts.saddle) fail(std::to_string(na) + " arcs, but 4 x #saddle = " + std::to_string(4 * counts.saddle));
  } else {
    if (counts.min + counts.max - np != chi)
      fail("#min + #max - #patches = " + std::to_string(counts.min) + " + " + std::to_string(counts.max) + " - " +
           std::to_string(np) + " != Euler characteristic " + std::to_string(chi) + " (one patch per primal saddle)");
    if (na != 2 * np) fail(std::to_string(na) + " arcs, but a quad complex has 2 x #patches = " + std::to_string(2 * np));
  }
  if (np == 0) fail("no patches: a quad complex needs at least one saddle");

  // Arcs: endpoints and mesh-edge paths.
  for (int i = 0; i < na; ++i) {
    const Arc& a = c.arcs[i];
    const std::string name = "arc " + std::to_string(i);
    for (int n : a.nodes)
      if (n < 0 || n >= nn) fail(name + " references node " + std::to_string(n) + " of " + std::to_string(nn));
    const NodeType t0 = c.nodes[a.nodes[0]].type, t1 = c.nodes[a.nodes[1]].type;
    if (primal && !(t0 == NodeType::Saddle && is_extremum(t1)))
      fail(name + " joins a " + to_string(t0) + " and a " + to_string(t1) + "; primal arcs run from a saddle to an extremum");
    if (!primal && !(t0 == NodeType::Min && t1 == NodeType::Max))
      fail(name + " joins a " + to_string(t0) + " and a " + to_string(t1) + "; dual arcs run from a min to a max");
    if (a.path.size() < 2) fail(name + " has a path of " + std::to_string(a.path.size()) + " vertex");
    if (a.path.front() != c.nodes[a.nodes[0]].vertex || a.path.back() != c.nodes[a.nodes[1]].vertex)
      fail(name + ": its path does not run from the vertex of node " + std::to_string(a.nodes[0]) + " to that of node " +
           std::to_string(a.nodes[1]));
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      if (a.path[k] < 0 || a.path[k] >= nv) fail(name + ": path vertex " + std::to_string(a.path[k]) + " outside the mesh");
      if (k > 0 && !adjacent(mesh, a.path[k - 1], a.path[k]))
        fail(name + ": path steps from vertex " + std::to_string(a.path[k - 1]) + " to " + std::to_string(a.path[k]) +
             ", which is not a mesh edge");
    }
  }

  // Patches: corners, sides, each arc used twice in opposite directions.
  std::vector<int> forward_uses(na, 0), backward_uses(na, 0);
  // Corner links per node: for each patch corner at node n, the arc leaving
  // (arcs[k]) and the arc arriving (arcs[k-1]); they must chain into one cycle.
  std::vector<std::vector<std::pair<int, int>>> corners(nn);
  for (int p = 0; p < np; ++p) {
    const Patch& patch = c.patches[p];
    const std::string name = "patch " + std::to_string(p);
    for (int k = 0; k < 4; ++k) {
      if (patch.nodes[k] < 0 || patch.nodes[k] >= nn) fail(name + " references node " + std::to_string(patch.nodes[k]));
      if (patch.arcs[k] < 0 || patch.arcs[k] >= na) fail(name + " references arc " + std::to_string(patch.arcs[k]));
    }
    int mins = 0, maxs = 0;
    for (int k = 0; k < 4; ++k) {
      const NodeType t = c.nodes[patch.nodes[k]].type, u = c.nodes[patch.nodes[(k + 1) % 4]].type;
      if (primal && (t == NodeType::Saddle) == (u == NodeType::Saddle))
        fail(name + ": corners " + std::to_string(k) + " and " + std::to_string((k + 1) % 4) +
             " are not a saddle and an extremum");
      if (!primal && t == u) fail(name + ": neighbouring corners " + std::to_string(k) + " are both " + to_string(t));
      if (t == NodeType::Min) ++mins;
      if (t == NodeType::Max) ++maxs;
      const Arc& a = c.arcs[patch.arcs[k]];
      if (a.nodes[0] == patch.nodes[k] && a.nodes[1] == patch.nodes[(k + 1) % 4]) ++forward_uses[patch.arcs[k]];
      else if (a.nodes[1] == patch.nodes[k] && a.nodes[0] == patch.nodes[(k + 1) % 4]) ++backward_uses[patch.arcs[k]];
      else
        fail(name + ": side " + std::to_string(k) + " is arc " + std::to_string(patch.arcs[k]) +
             ", which does not join its corners " + std::to_string(patch.nodes[k]) + " and " +
             std::to_string(patch.nodes[(k + 1) % 4]));
      corners[patch.nodes[k]].push_back({patch.arcs[k], patch.arcs[(k + 3) % 4]});
    }
    if (primal ? (mins != 1 || maxs != 1) : (mins != 2 || maxs != 2))
      fail(name + " has " + std::to_string(mins) + " min and " + std::to_string(maxs) + " max corners");
  }
  for (int i = 0; i < na; ++i)
    if (forward_uses[i] != 1 || backward_uses[i] != 1)
      fail("arc " + std::to_string(i) + " is a side of " + std::to_string(forward_uses[i]) + " + " +
           std::to_string(backward_uses[i]) + " patches (forward + backward); it must be one of each");
  // Around each node the corners chain: the arc arriving in one corner leaves in the next.
  std::vector<int> valence = c.node_valences();
  for (int n = 0; n < nn; ++n) {
    const auto& list = corners[n];
    const std::string name = "node " + std::to_string(n);
    if (list.empty()) fail(name + " is a corner of no patch");
    if (static_cast<int>(list.size()) != valence[n])
      fail(name + " has " + std::to_string(valence[n]) + " arcs but " + std::to_string(list.size()) + " patch corners");
    std::map<int, int> by_arriving;
    for (int i = 0; i < static_cast<int>(list.size()); ++i) by_arriving[list[i].second] = i;
    int at = 0, steps = 0;
    do {
      auto it = by_arriving.find(list[at].first);
      if (it == by_arriving.end()) fail(name + ": the patches around it do not close up");
      at = it->second;
      ++steps;
    } while (at != 0 && steps <= static_cast<int>(list.size()));
    if (steps != static_cast<int>(list.size()))
      fail(name + ": its patch corners form several cycles (the complex is not a surface there)");
  }

  // Ownership.
  for (int v = 0; v < nv; ++v) {
    const int p = c.vertex_patch[v];
    if (is_node_vertex[v] && p != -1) fail("vertex " + std::to_string(v) + " is a node but is owned by patch " + std::to_string(p));
    if (!is_node_vertex[v] && (p < 0 || p >= np))
      fail("vertex " + std::to_string(v) + " is owned by patch " + std::to_string(p) + " of " + std::to_string(np));
  }
}

Patch starting_at_min(const Complex& c, const Patch& p) {
  int k = 0;
  while (k < 4 && c.nodes[p.nodes[k]].type != NodeType::Min) ++k;
  Patch r;
  for (int i = 0; i < 4; ++i) {
    r.nodes[i] = p.nodes[(k + i) % 4];
    r.arcs[i] = p.arcs[(k + i) % 4];
  }
  return r;
}

std::vector<std::array<int, 2>> arc_patches(const Complex& c) {
  std::vector<std::array<int, 2>> sides(c.arcs.size(), {{-1, -1}});
  for (int p = 0; p < static_cast<int>(c.patches.size()); ++p)
    for (int k = 0; k < 4; ++k) {
      const int a = c.patches[p].arcs[k];
      sides[a][c.arcs[a].nodes[0] == c.patches[p].nodes[k] ? 0 : 1] = p;
    }
  return sides;
}

std::vector<std::vector<Corner>> corners_around_nodes(const Complex& c) {
  // Corner k of a patch spans counter-clockwise from its leaving arc arcs[k] to
  // its arriving arc arcs[k-1]; the next corner around the node leaves along that arc.
  std::vector<std::vector<Corner>> unordered(c.nodes.size()), ordered(c.nodes.size());
  for (int p = 0; p < static_cast<int>(c.patches.size()); ++p)
    for (int k = 0; k < 4; ++k) unordered[c.patches[p].nodes[k]].push_back({p, k});
  for (std::size_t n = 0; n < c.nodes.size(); ++n) {
    const auto& list = unordered[n];
    if (list.empty()) continue;
    std::map<int, std::size_t> by_leaving;
    for (std::size_t i = 0; i < list.size(); ++i) by_leaving[c.patches[list[i].patch].arcs[list[i].k]] = i;
    std::size_t at = 0;
    for (std::size_t step = 0; step < list.size(); ++step) {
      ordered[n].push_back(list[at]);
      const auto it = by_leaving.find(c.patches[list[at].patch].arcs[(list[at].k + 3) % 4]);
      if (it == by_leaving.end()) break;
      at = it->second;
    }
  }
  return ordered;
}

namespace {

io::Json counts_json(const CriticalCounts& c) { return io::Json{{"min", c.min}, {"max", c.max}, {"saddle", c.saddle}}; }
CriticalCounts counts_from(const io::Json& j) {
  return CriticalCounts{j.at("min").get<int>(), j.at("max").get<int>(), j.at("saddle").get<int>()};
}

}  // namespace

io::Json to_json(const Complex& c, const io::Json& header) {
  io::Json doc = header;
  doc["mesh_fingerprint"] = c.mesh_fingerprint;
  doc["mesh_vertices"] = c.mesh_vertices;
  doc["kind"] = to_string(c.kind);
  doc["source"] = c.source;
  const Simplification& s = c.simplification;
  doc["simplification"] = {{"threshold", s.threshold},
                           {"automatic", s.automatic},
                           {"before", counts_json(s.before)},
                           {"after", counts_json(s.after)},
                           {"cancellations", s.cancellations},
                           {"anticancellations", s.anticancellations},
                           {"low_valence_before", s.low_valence_before},
                           {"low_valence_after", s.low_valence_after}};
  io::Json nodes = io::Json::array();
  for (const Node& n : c.nodes)
    nodes.push_back({{"vertex", n.vertex}, {"type", to_string(n.type)}, {"multiplicity", n.multiplicity}});
  io::Json arcs = io::Json::array();
  for (const Arc& a : c.arcs) arcs.push_back({{"nodes", a.nodes}, {"path", a.path}});
  io::Json patches = io::Json::array();
  for (const Patch& p : c.patches) patches.push_back({{"nodes", p.nodes}, {"arcs", p.arcs}});
  doc["nodes"] = std::move(nodes);
  doc["arcs"] = std::move(arcs);
  doc["patches"] = std::move(patches);
  doc["vertex_patch"] = c.vertex_patch;
  return doc;
}

Complex from_json(const io::Json& doc, const std::string& source) {
  Complex c;
  try {
    c.kind = doc.at("kind") == "primal" ? ComplexKind::Primal : ComplexKind::Dual;
    c.mesh_fingerprint = doc.at("mesh_fingerprint").get<std::string>();
    c.mesh_vertices = doc.at("mesh_vertices").get<int>();
    if (doc.contains("source")) c.source = doc.at("source");
    if (doc.contains("simplification")) {
      const io::Json& s = doc.at("simplification");
      c.simplification.threshold = s.at("threshold").get<double>();
      c.simplification.automatic = s.at("automatic").get<bool>();
      c.simplification.before = counts_from(s.at("before"));
      c.simplification.after = counts_from(s.at("after"));
      c.simplification.anticancellations = s.at("anticancellations").get<int>();
      c.simplification.cancellations = s.value("cancellations", 0);
      c.simplification.low_valence_before = s.value("low_valence_before", 0);
      c.simplification.low_valence_after = s.value("low_valence_after", 0);
    }
    for (const io::Json& n : doc.at("nodes")) {
      Node node;
      node.vertex = n.at("vertex").get<int>();
      const std::string type = n.at("type").get<std::string>();
      node.type = type == "min" ? NodeType::Min : type == "max" ? NodeType::Max : NodeType::Saddle;
      node.multiplicity = n.value("multiplicity", 1);
      c.nodes.push_back(node);
    }
    for (const io::Json& a : doc.at("arcs")) {
      Arc arc;
      arc.nodes = {a.at("nodes")[0].get<int>(), a.at("nodes")[1].get<int>()};
      arc.path = a.at("path").get<std::vector<int>>();
      c.arcs.push_back(std::move(arc));
    }
    for (const io::Json& p : doc.at("patches")) {
      Patch patch;
      for (int k = 0; k < 4; ++k) {
        patch.nodes[k] = p.at("nodes")[k].get<int>();
        patch.arcs[k] = p.at("arcs")[k].get<int>();
      }
      c.patches.push_back(patch);
    }
    c.vertex_patch = doc.at("vertex_patch").get<std::vector<int>>();
  } catch (const io::Json::exception& e) {
    throw InputError(source + ": not a complex document (" + e.what() + ")");
  }
  return c;
}

Complex read_complex(const std::string& path, const mesh::TriMesh& mesh) {
  const std::string name = io::display_name(path);
  const io::Json doc = io::read_document(path, "complex");
  Complex c = from_json(doc, name);
  mesh::require_same_mesh(mesh::fingerprint(mesh), c.mesh_fingerprint, name);
  validate_complex(mesh, c, name);
  return c;
}

void write_complex(const std::string& path, const Complex& complex, const io::Json& header) {
  io::write_document(path, to_json(complex, header));
}

}  // namespace ssq::complex
