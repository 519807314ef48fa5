#!/usr/bin/env bash
# ssq-relax + ssq-remesh end to end on the 40×40 torus (Fig. 12 of the paper):
# eigenfunctions 8, 16, 32 (positions in the ascending generalized spectrum,
# so columns 7, 15, 31), primal and quasi-dual, 8×8 quads per patch. Every
# output vertex must have valence 4, the output must be all quads, watertight,
# oriented like the input, of the input's genus, and the parameter document
# must validate and be consistent.
source "$(dirname "$0")/lib.sh"


ssq-generate torus -o torus.obj
ssq-laplace -q torus.obj --mass M.mtx -o L.mtx
ssq-eigs -q L.mtx --mass M.mtx -k 34 -o torus.eigs
for column in 7 15 31; do
  ssq-msc -q torus.obj torus.eigs --vector "$column" -o "p$column.json"
  ssq-dual -q torus.obj "p$column.json" -o "d$column.json"
  for kind in p d; do
    name="$kind$column"
    # --best-effort: the quad mesh's validity must not depend on the parameterization's quality.
    ssq-relax -q torus.obj "$name.json" --best-effort -o "$name.param.json" 2>"$name.err" ||
      fail "ssq-relax on $name failed: $(cat "$name.err")"
    ssq-remesh -q torus.obj "$name.param.json" -d 8 -o "$name.quad.obj"
    # Counts: nodes + arcs·7 + patches·49 vertices, patches·64 quads.
    read -r nodes arcs patches < <(python3 -c "
import json; d = json.load(open('$name.param.json'))['complex']
print(len(d['nodes']), len(d['arcs']), len(d['patches']))")
    vertices=$(grep -c '^v ' "$name.quad.obj")
    faces=$(grep -c '^f ' "$name.quad.obj")
    [ "$vertices" -eq $((nodes + 7 * arcs + 49 * patches)) ] || fail "$name: $vertices vertices"
    [ "$faces" -eq $((64 * patches)) ] || fail "$name: $faces faces"
    # Valence 4 everywhere, every face a quad, every edge in exactly two faces, once each way.
    awk -v name="$name" '
      /^f / { if (NF != 5) { print name ": a face with " NF - 1 " corners"; bad = 1 }
              for (k = 2; k <= 5; ++k) { a = $k; b = $(k % 4 + 2); sub(/\/.*/, "", a); sub(/\/.*/, "", b)
                directed[a " " b]++; key = (a < b) ? a " " b : b " " a; if (!(key in edge)) { edge[key] = 1; deg[a]++; deg[b]++ } } }
      END { for (d in directed) { split(d, p, " "); if (directed[d] != 1 || directed[p[2] " " p[1]] != 1) { print name ": edge " d " not shared by two oppositely oriented quads"; bad = 1; break } }
            for (v in deg) if (deg[v] != 4) { print name ": vertex " v " has valence " deg[v]; bad = 1; break }
            exit bad }' "$name.quad.obj" || fail "$name: quad mesh is not a valence-4 closed manifold"
    echo "$name: $patches patches, $vertices vertices, all valence 4"
  done
done

# The iteration log and the distortion figure are present and consistent.
python3 - <<'PY' || fail "parameter document inconsistent"
import json
d = json.load(open("d31.param.json"))
assert d["format"] == "ssq-param" and d["iterations"], "no iterations"
assert abs(d["parametric_distortion"] - d["distortion"]["mean"]) < 1e-12
n = d["mesh_vertices"]
assert len(d["vertex_patch"]) == n and len(d["uv"]) == n
for p, (s, t) in zip(d["vertex_patch"], d["uv"]):
    assert p == -1 or (-1e-6 <= s <= 1 + 1e-6 and -1e-6 <= t <= 1 + 1e-6), "vertex out of its square"
PY

# --target-faces derives N from the patch count; PLY with patch ids.
ssq-remesh -q torus.obj d31.param.json --target-faces 1280 --patch-ids -o t.ply
head -c 400 t.ply | grep -q "property int label" || fail "no patch labels in the PLY"
no_leftovers
echo "relax: ok"
