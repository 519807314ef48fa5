#!/usr/bin/env bash
# The pipeline on real meshes of ../shared/meshes (skipped without them):
# eigenvector 32 (column 31), primal and quasi-dual. The complexes must chart
# from their arcs (no "charting from ownership" fallback, no chart defect),
# and the remesh must be a valid quad mesh of the input's topology (all quads,
# watertight, manifold, oriented, genus and components kept) whose
# extraordinary vertices are exactly the complex's irregular nodes, with a
# mean angle within 1.5 degrees of 90. (Flip-freedom is not reached on every
# shared mesh for this fixed eigenvector; see bench/results/relax-sweep.md.)
# At eigenvector 60, in the paper's range of most desirable complexes (40-80,
# §3.1), the same and flip-freedom too. Then the
# driver with its defaults: a valid quad mesh (flip-free too) within ±15 % of
# the default face target, whose fairing lowers angle sigma at the same
# Hausdorff distance. Refinement (§5.2.3) must never make the relaxation
# worse and must help on some of these complexes.
source "$(dirname "$0")/lib.sh"
need_shared

# check_remesh MESH NAME KIND PARAM topology|valid: remesh at 8x8 and check it.
check_remesh() {
  local mesh=$1 name=$2 kind=$3 param=$4 required=$5
  ssq-remesh -q "$mesh" "$param" -d 8 -o quad.obj
  ssq-quality "$mesh" quad.obj --json >quality.json
  python3 - "$name" "$kind" "$param" "$required" <<'PY' || fail "$name $kind: quad mesh checks failed"
import json, sys
name, kind, param, required = sys.argv[1:]
q = json.load(open("quality.json"))
p = json.load(open(param))
corners = {}
for patch in p["complex"]["patches"]:
  for n in patch["nodes"]:
    corners[n] = corners.get(n, 0) + 1
irregular = sum(1 for k in corners.values() if k != 4)
c = q["checks"]
problems = [k for k in ("all_quads", "watertight", "manifold", "oriented", "topology_preserved") if not c[k]]
if required == "valid" and not q["valid"]:
  problems.append("not valid: " + "; ".join(q["failures"]))
if p["chart_defects"]:
  problems.append("%d chart defects" % p["chart_defects"])
if q["valence"]["extraordinary"] != irregular:
  problems.append("%d extraordinary vertices, %d irregular nodes" % (q["valence"]["extraordinary"], irregular))
if abs(q["angles"]["mean"] - 90) > 1.5:
  problems.append("angle mean %.2f" % q["angles"]["mean"])
print("%s %s: %d patches, angle %.2f +- %.2f, %d flipped triangles in the charts, Hausdorff %.4f" % (
  name, kind, len(p["complex"]["patches"]), q["angles"]["mean"], q["angles"]["sigma"],
  p["distortion"]["flipped_triangles"], q["distance"]["hausdorff_relative"]))
for x in problems:
  print("%s %s: %s" % (name, kind, x))
sys.exit(1 if problems else 0)
PY
}

# complexes MESH EIGENVECTOR: p.json and d.json, its primal and quasi-dual complex (1-based index).
complexes() {
  ssq-laplace -q "$1" --mass M.mtx -o L.mtx
  ssq-eigs -q L.mtx --mass M.mtx -k $(($2 + 2)) -o E.json
  ssq-msc -q "$1" E.json --vector $(($2 - 1)) -o p.json
  ssq-dual -q "$1" p.json -o d.json
}

for name in spot bob fandisk; do
  mesh=$SSQ_SHARED/meshes/$name.obj
  complexes "$mesh" 32
  for kind in p d; do
    ssq-relax "$mesh" "$kind.json" --best-effort -o "$name.$kind.param.json" 2>relax.err ||
      fail "$name $kind: ssq-relax failed: $(tail -1 relax.err)"
    ! grep -q "instead" relax.err || fail "$name $kind: $(grep -m1 instead relax.err)"
    ssq-relax -q "$mesh" "$kind.json" --best-effort --max-refinements 0 -o unrefined.json
    python3 - "$name.$kind.param.json" unrefined.json >>refinement.txt <<'PY'
import json, sys
(r, u) = (json.load(open(f)) for f in sys.argv[1:])
# As relaxed: before the final untangling, which refinements are judged by.
key = lambda p: (p["relaxed_distortion"]["flipped_triangles"], p["merged_edges"])
kept = sum(i["refinements"] for i in r["iterations"])
print(json.dumps({"run": sys.argv[1], "unrefined": key(u), "refined": key(r), "kept": kept}))
PY
    check_remesh "$mesh" "$name" "$kind" "$name.$kind.param.json" topology
  done
done
# Refinement by anti-cancellation (§5.2.3) is kept only when it helps: never
# more flipped chart triangles (then merged arc edges) than relaxing the
# input complex alone, and on these meshes it does help somewhere.
cat refinement.txt
python3 - <<'PY' || fail "refinement made a relaxation worse or never helped"
import json
runs = [json.loads(line) for line in open("refinement.txt")]
worse = [r for r in runs if r["refined"] > r["unrefined"]]
better = [r for r in runs if r["refined"] < r["unrefined"]]
raise SystemExit(1 if worse or not better or len(runs) != 6 else 0)
PY
# Eigenvector 60: valid, flip-free included.
for name in spot bob fandisk; do
  mesh=$SSQ_SHARED/meshes/$name.obj
  complexes "$mesh" 60
  for kind in p d; do
    ssq-relax -q "$mesh" "$kind.json" --best-effort -o "$name.$kind.60.param.json" ||
      fail "$name $kind: ssq-relax failed at eigenvector 60"
    check_remesh "$mesh" "$name" "$kind" "$name.$kind.60.param.json" valid
  done
done
for name in spot bob fandisk; do
  mesh=$SSQ_SHARED/meshes/$name.obj
  ssq-quadrangulate -q "$mesh" -o "$name.auto.obj" --keep "$name.work" 2>driver.err ||
    fail "$name: ssq-quadrangulate failed: $(tail -1 driver.err)"
  jq -e '.valid' "$name.work/pipeline.json" >/dev/null ||
    fail "$name: the driver's result is not valid: $(jq -c .failures "$name.work/pipeline.json")"
  jq -e '(0.6 * .input.vertices) as $target | (.quad.quads - $target | fabs) <= 0.15 * $target' \
    "$name.work/quality.json" >/dev/null || fail "$name: $(jq .quad.quads "$name.work/quality.json") quads off target"
  echo "$name driver: $(jq -c '[.quad.quads, .angles.sigma, .distance.hausdorff_relative]' "$name.work/quality.json")"
  # Its result is faired and offset: lower angle sigma than the same remesh unfaired and on the
  # surface, no further from the input than fairing's own samples allow (input vertices, edge midpoints and triangle centroids;
  # ssq-quality's denser sampling finds up to 3.1 % more, along fandisk's creases; without the
  # edge midpoints 9 %).
  ssq-remesh -q "$mesh" "$name.work/param.json" --target-faces "$(jq .target_faces "$name.work/pipeline.json")" \
    --fair 0 --offset 0 -o unfaired.obj
  ssq-quality "$mesh" unfaired.obj --json >unfaired.json
  jq -e -s '.[0].angles.sigma < .[1].angles.sigma and
            .[0].distance.hausdorff_relative <= 1.05 * .[1].distance.hausdorff_relative + 1e-6' \
    "$name.work/quality.json" unfaired.json >/dev/null ||
    fail "$name: fairing did not lower sigma at the same distance: $(jq -c -s '[.[].angles.sigma, .[].distance.hausdorff_relative]' "$name.work/quality.json" unfaired.json)"
  # Fitting brings the quads no further from the input than the raw samples; on spot it reaches
  # the horn tips, a quad wide, that the raw samples cut off (6.4 % of the diagonal away).
  ssq-remesh -q "$mesh" "$name.work/param.json" --target-faces "$(jq .target_faces "$name.work/pipeline.json")" \
    --fit 0 --fair 0 --offset 0 -o raw.obj
  ssq-quality "$mesh" raw.obj --json >raw.json
  gain=1.03
  [ "$name" = spot ] && gain=0.5
  jq -e -s --argjson gain "$gain" '.[0].distance.hausdorff_relative <= $gain * .[1].distance.hausdorff_relative + 1e-6' \
    unfaired.json raw.json >/dev/null ||
    fail "$name: fitting did not bring the quads nearer (x $gain): $(jq -c -s '[.[].distance.hausdorff_relative]' unfaired.json raw.json)"
done
no_leftovers
echo "quads_shared: ok"
