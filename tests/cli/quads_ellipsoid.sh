#!/usr/bin/env bash
# The whole pipeline on an ellipsoid (an icosahedron subdivided 4 times, 2562
# vertices, axes 1, 0.9, 0.8, so that no eigenvalue is repeated and the
# eigenvector does not depend on the eigensolver's choice of basis in an
# eigenspace): ssq-relax (which must reach a bijective parameterization),
# ssq-remesh -d 8, ssq-quality. Its complexes have nodes of valence 3 and 5,
# so this checks the parts the valence-4 torus cannot: the charts around
# irregular nodes and point location across the z^(4/k) sectors. Every case
# must give a valid quad mesh (all quads, watertight, manifold, oriented,
# genus 0, no flipped or inverted quad), a mean angle within 1 degree of 90,
# a Hausdorff distance at most 1 % of the bounding-box diagonal and
# extraordinary vertices exactly at the irregular nodes, and an angle sigma of
# at most 10 degrees (the primal complex of eigenvector 32, column 31,
# reaches 10.8 without ssq-remesh's fairing, 8.0 with it). Fairing must lower
# sigma and keep the Hausdorff distance.
source "$(dirname "$0")/lib.sh"

make_ellipsoid ellipsoid.obj
ssq-laplace -q ellipsoid.obj --mass M.mtx -o L.mtx
ssq-eigs -q L.mtx --mass M.mtx -k 34 -o ellipsoid.eigs
for case in d15 d31 p31; do
  kind=${case:0:1} column=${case:1}
  ssq-msc -q ellipsoid.obj ellipsoid.eigs --vector "$column" -o p.json
  [ "$kind" = p ] || ssq-dual -q ellipsoid.obj p.json -o d.json
  ssq-relax -q ellipsoid.obj "$kind.json" -o "$kind.param.json" 2>"$kind.err" ||
    fail "ssq-relax on the ellipsoid's $case complex: $(cat "$kind.err")"
  ssq-remesh -q ellipsoid.obj "$kind.param.json" -d 8 -o "$kind.quad.obj"
  ssq-quality ellipsoid.obj "$kind.quad.obj" --json >"$kind.quality.json"
  ssq-remesh -q ellipsoid.obj "$kind.param.json" -d 8 --fair 0 --offset 0 -o "$kind.unfaired.obj"
  ssq-quality ellipsoid.obj "$kind.unfaired.obj" --json >"$kind.unfaired.json"
  python3 - "$kind" "$column" <<'PY' || fail "ellipsoid $case: quality targets missed"
import json, sys
kind, column = sys.argv[1], sys.argv[2]
label = "ellipsoid %s %s" % ("primal" if kind == "p" else "dual", column)
q = json.load(open(kind + ".quality.json"))
unfaired = json.load(open(kind + ".unfaired.json"))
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
# Fairing (on by default) lowers the angle spread and keeps the distance to the input.
if not unfaired["valid"]:
    problems.append("not valid without fairing: " + ", ".join(unfaired["failures"]))
if q["angles"]["sigma"] >= unfaired["angles"]["sigma"]:
    problems.append("fairing did not lower angle sigma (%.2f -> %.2f)" % (unfaired["angles"]["sigma"], q["angles"]["sigma"]))
if q["distance"]["hausdorff_relative"] > unfaired["distance"]["hausdorff_relative"] * 1.02 + 1e-6:
    problems.append("fairing raised the Hausdorff distance (%.5f -> %.5f)" % (
        unfaired["distance"]["hausdorff_relative"], q["distance"]["hausdorff_relative"]))
if q["valence"]["extraordinary"] != irregular:
    problems.append("%d extraordinary vertices, %d irregular nodes" % (q["valence"]["extraordinary"], irregular))
print("%s: %d patches, angle %.2f +- %.2f deg (unfaired +- %.2f), Hausdorff %.4f, %d extraordinary" % (
    label, len(complex_["patches"]), q["angles"]["mean"], q["angles"]["sigma"], unfaired["angles"]["sigma"],
    q["distance"]["hausdorff_relative"], q["valence"]["extraordinary"]))
for p in problems:
    print("%s: %s" % (label, p))
sys.exit(1 if problems else 0)
PY
done
no_leftovers
echo "quads_ellipsoid: ok"
