#!/usr/bin/env bash
# The whole pipeline on a sphere (icosahedron subdivided 4 times, 2562
# vertices): eigenvector 32 (column 31), primal and quasi-dual complexes,
# ssq-relax, ssq-remesh -d 8, ssq-quality. A sphere's complexes have nodes of
# valence 3 and 5, so this checks the parts the valence-4 torus cannot: the
# charts around irregular nodes, point location across the z^(4/k) sectors,
# and the issue's element-quality targets: a valid quad mesh (all quads,
# watertight, manifold, oriented, genus 0, no flipped or inverted quad), mean
# angle within 1 degree of 90, angle sigma at most 10 degrees, Hausdorff
# distance at most 1 % of the bounding-box diagonal, and extraordinary
# vertices exactly at the complex's irregular nodes.
source "$(dirname "$0")/lib.sh"

ssq-generate -q sphere --subdivisions 4 -o sphere.obj
ssq-laplace -q sphere.obj --mass M.mtx -o L.mtx
ssq-eigs -q L.mtx --mass M.mtx -k 34 -o sphere.eigs
ssq-msc -q sphere.obj sphere.eigs --vector 31 -o p.json
ssq-dual -q sphere.obj p.json -o d.json
for kind in p d; do
  ssq-relax -q sphere.obj "$kind.json" -o "$kind.param.json" 2>"$kind.err" ||
    fail "ssq-relax on the sphere's $kind complex: $(cat "$kind.err")"
  ssq-remesh -q sphere.obj "$kind.param.json" -d 8 -o "$kind.quad.obj"
  ssq-quality sphere.obj "$kind.quad.obj" --json >"$kind.quality.json"
  python3 - "$kind" <<'PY' || fail "sphere $kind: quality targets missed"
import json, sys
kind = sys.argv[1]
q = json.load(open(kind + ".quality.json"))
complex_ = json.load(open(kind + ".param.json"))["complex"]
corners = {}
for patch in complex_["patches"]:
    for n in patch["nodes"]:
        corners[n] = corners.get(n, 0) + 1
irregular = sum(1 for k in corners.values() if k != 4)
problems = []
if not q["valid"]:
    problems.append("not valid: " + ", ".join(q["failures"]))
if abs(q["angles"]["mean"] - 90) > 1:
    problems.append("angle mean %.2f" % q["angles"]["mean"])
if q["angles"]["sigma"] > 10:
    problems.append("angle sigma %.2f" % q["angles"]["sigma"])
if q["distance"]["hausdorff_relative"] > 0.01:
    problems.append("Hausdorff %.4f of the diagonal" % q["distance"]["hausdorff_relative"])
if q["valence"]["extraordinary"] != irregular:
    problems.append("%d extraordinary vertices, %d irregular nodes" % (q["valence"]["extraordinary"], irregular))
print("sphere %s: %d patches, angle %.2f +- %.2f deg, Hausdorff %.4f, %d extraordinary" % (
    kind, len(complex_["patches"]), q["angles"]["mean"], q["angles"]["sigma"],
    q["distance"]["hausdorff_relative"], q["valence"]["extraordinary"]))
for p in problems:
    print("sphere %s: %s" % (kind, p))
sys.exit(1 if problems else 0)
PY
done
no_leftovers
echo "quads_sphere: ok"
