#!/usr/bin/env bash
# ssq-quadrangulate on an assembly: a mesh of several closed parts (a unit
# sphere, a torus beside it, a sphere of radius 0.5 above). Each connected
# component is remeshed by its own ssq-quadrangulate with a share of the face
# target proportional to its area; the joined result must be a valid quad
# mesh with the input's components and genus, within ±15 % of the target,
# every part's quads where that part is, and commands.sh must re-run every
# part to the same bytes; a part of 4 vertices is remeshed too. The per-stage
# tools still refuse several components.
source "$(dirname "$0")/lib.sh"

ssq-generate -q sphere --subdivisions 3 -o sphere.obj
ssq-generate -q torus --major 40 --minor 20 -o torus.obj
# Each part's vertices are numbered after the previous parts'.
awk 'FNR == 1 { part++; base = count }
     /^v / { count++; x = $2; y = $3; z = $4
             if (part == 2) x += 3; if (part == 3) { x *= 0.5; y = 0.5 * y + 2.5; z *= 0.5 }
             printf "v %.17g %.17g %.17g\n", x, y, z; next }
     /^f / { printf "f %d %d %d\n", $2 + base, $3 + base, $4 + base }' sphere.obj torus.obj sphere.obj > assembly.obj

ssq-quadrangulate assembly.obj -o quads.obj --target-faces 1500 --keep work 2> driver.err ||
  fail "the driver failed on an assembly: $(tail -1 driver.err)"
ssq-quality -q assembly.obj quads.obj --json -o quality.json
jq -e '.valid and .topology.components == 3 and .topology.genus == 1 and .input.components == 3' quality.json >/dev/null ||
  fail "not a valid quad mesh of the three parts: $(jq -c '[.failures, .topology.components, .topology.genus]' quality.json)"
jq -e '.quad.quads >= 1275 and .quad.quads <= 1725' quality.json >/dev/null ||
  fail "$(jq .quad.quads quality.json) quads for a target of 1500"
jq -e '(.components | length) == 3 and all(.components[]; .valid) and .valid' work/pipeline.json >/dev/null ||
  fail "pipeline.json does not record the three parts: $(jq -c .components work/pipeline.json)"
# Shares by area: the small sphere has a quarter of the unit sphere's area.
jq -e '.components as $c | ($c[2].target_faces * 4 - $c[0].target_faces | fabs) <= 8
       and ($c | map(.target_faces) | add | . - 1500 | fabs) <= 3' work/pipeline.json >/dev/null ||
  fail "targets not shared by area: $(jq -c '[.components[] | [.area, .target_faces]]' work/pipeline.json)"
for k in 1 2 3; do
  [ -f "work/component.$k/pipeline.json" ] || fail "no work folder for component $k"
done
# Every quad lies on its own part: the unit sphere's within x < 1.5 and y < 1.5,
# the torus's beyond x = 1.5, the small sphere's above y = 1.5.
awk '/^v / { n++; x[n] = $2; y[n] = $3 }
     /^f / { f++; cx = (x[$2] + x[$3] + x[$4] + x[$5]) / 4; cy = (y[$2] + y[$3] + y[$4] + y[$5]) / 4
             part = cx > 1.5 ? 2 : (cy > 1.5 ? 3 : 1); if (part < last) { print "face " f " out of order"; exit 1 }
             last = part; seen[part]++ }
     END { if (!seen[1] || !seen[2] || !seen[3]) { print "a part has no quads"; exit 1 } }' quads.obj ||
  fail "the parts' quads are not joined in component order"

# The record re-runs each part to the same quads (the join is the driver's own step).
for k in 1 2 3; do cp "work/component.$k.quads.obj" "first.$k.obj"; rm "work/component.$k.quads.obj"; done
sh work/commands.sh 2> rerun.err || fail "commands.sh failed: $(tail -1 rerun.err)"
for k in 1 2 3; do
  cmp -s "first.$k.obj" "work/component.$k.quads.obj" || fail "commands.sh remeshed component $k differently"
done

# A part as coarse as a tetrahedron (4 vertices, too few for a complex with a
# saddle) a tenth the size of the sphere beside it, given the fewest quads of any part (6): bisected
# first, it gets a valid patch of quads too.
printf 'v 3.1 0.1 0.1\nv 2.9 -0.1 0.1\nv 2.9 0.1 -0.1\nv 3.1 -0.1 -0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' >tetrahedron.obj
ssq-generate -q sphere --subdivisions 2 -o coarse-sphere.obj
awk 'FNR == 1 { part++; base = count } /^v / { count++; print; next }
     /^f / { printf "f %d %d %d\n", $2 + base, $3 + base, $4 + base }' coarse-sphere.obj tetrahedron.obj >with-tetrahedron.obj
ssq-quadrangulate -q with-tetrahedron.obj -o small-part.obj --target-faces 100 --keep small 2> small.err ||
  fail "the driver failed on a part of 4 vertices: $(tail -1 small.err)"
jq -e '.valid and .topology.components == 2' small/quality.json >/dev/null ||
  fail "sphere and tetrahedron: $(jq -c '[.failures, .topology.components]' small/quality.json)"

# One stage alone still needs one connected surface.
expect_status 65 ssq-laplace assembly.obj -o L.mtx
grep -q 'connected components' "$WORK/stderr" || fail "ssq-laplace did not say why: $(cat "$WORK/stderr")"
no_leftovers
echo "assembly: ok"
