#!/usr/bin/env bash
# The driver: --target-faces lands within ±15 % of the target, the result is
# a valid quad mesh, the kept work folder's commands.sh re-runs the stages to
# the same bytes, pipeline.json records every stage and the verdict, and
# --require-valid writes only valid results; a large target widens the band,
# and past --max-band-pairs the band is extrapolated by Weyl's law;
# among valid candidates the closest to the input is chosen, and a grid
# wound round a thin torus's tube does not end the search nor, on a genus-8
# surface, win over farther grids that are not wound; an inside-out input is
# warned about and its quads keep its orientation; quiet, the stages' stderr
# is kept in the work folder and passed on only when a stage stops the run;
# with --align the first good candidate of the ranking is taken.
source "$(dirname "$0")/lib.sh"

make_ellipsoid ellipsoid.obj
for target in 600 3000; do
  ssq-quadrangulate -q ellipsoid.obj -o "quads$target.obj" --target-faces "$target" --keep "work$target" 2>/dev/null ||
    fail "ssq-quadrangulate --target-faces $target failed"
  faces=$(grep -c '^f ' "quads$target.obj")
  python3 -c "import sys; sys.exit(0 if abs($faces - $target) <= 0.15 * $target else 1)" ||
    fail "--target-faces $target gave $faces faces"
  jq -e '.valid' "work$target/quality.json" >/dev/null || fail "--target-faces $target: $(jq -c .failures "work$target/quality.json")"
  [ "$(jq -c '[.valid, .failures]' "work$target/pipeline.json")" = "$(jq -c '[.valid, .failures]' "work$target/quality.json")" ] ||
    fail "pipeline.json's verdict differs from quality.json's"
  stages=$(jq '.stages | length' "work$target/pipeline.json")
  [ "$stages" -ge 8 ] || fail "pipeline.json lists $stages stages"
  echo "target $target: $faces faces, $stages stages"
done
# - is stdout (OBJ) and stdin: the same bytes as from and to files, nothing named "-".
ssq-quadrangulate -q ellipsoid.obj -o - --target-faces 600 >stdout.obj 2>/dev/null || fail "ssq-quadrangulate -o - failed"
cmp -s stdout.obj quads600.obj && [ ! -e ./- ] || fail "-o - did not write the result to stdout"
ssq-quadrangulate -q - -o stdin.obj --target-faces 600 <ellipsoid.obj 2>/dev/null || fail "ssq-quadrangulate - failed"
cmp -s stdin.obj quads600.obj || fail "the input read from stdin gave other quads"
# The same ellipsoid a thousandth the size, 10^7 times its size from the origin (a
# georeferenced part in metres): still valid and on target. Orientation used to be
# judged by a Newell normal of the positions themselves, which cancelled there.
awk '/^v / {printf "v %.17g %.17g %.17g\n", 1e-3 * $2 + 1e4, 1e-3 * $3 - 2e4, 1e-3 * $4 + 3e4; next} {print}' \
  ellipsoid.obj >far.obj
ssq-quadrangulate -q far.obj -o far.quads.obj --target-faces 600 --keep farwork 2>far.err || fail "ssq-quadrangulate far away failed"
! grep -q "point inward" far.err || fail "an outward surface was called inside out: $(grep "point inward" far.err)"
jq -e '.valid' farwork/quality.json >/dev/null || fail "far away: $(jq -c .failures farwork/quality.json)"
faces=$(grep -c '^f ' far.quads.obj)
python3 -c "import sys; sys.exit(0 if abs($faces - 600) <= 0.15 * 600 else 1)" || fail "far away: $faces faces"
# Turned inside out: one warning naming the file, and quads that keep the
# input's orientation (valid against it, so inside out too). The output goes
# into the work folder, which the run itself creates.
awk '/^f / {print "f", $2, $4, $3; next} {print}' ellipsoid.obj >inside-out.obj
ssq-quadrangulate -q inside-out.obj -o inwork/inside-out.quads.obj --target-faces 600 --keep inwork 2>inside-out.err ||
  fail "ssq-quadrangulate on the inside-out ellipsoid failed: $(tail -1 inside-out.err)"
[ -s inwork/inside-out.quads.obj ] || fail "no output in the work folder"
[ "$(grep -c "inside-out.obj: the faces point inward" inside-out.err)" = 1 ] ||
  fail "expected one inside-out warning, got: $(cat inside-out.err)"
jq -e '.valid' inwork/quality.json >/dev/null || fail "inside out: $(jq -c .failures inwork/quality.json)"
# An input with zero-area triangles (a cap and, elsewhere, two needles) is
# prepared once: the stages read that (input.obj in the work folder), so the
# warning comes once, and the result is valid against the input as given.
python3 "$SSQ_SOURCE/tests/cli/split_side.py" ellipsoid.obj capped1.obj cap
python3 "$SSQ_SOURCE/tests/cli/split_side.py" capped1.obj degenerate.obj needle 3000
ssq-quadrangulate degenerate.obj -o degenerate.quads.obj --target-faces 600 --keep degwork 2>degenerate.err ||
  fail "ssq-quadrangulate on zero-area triangles failed: $(tail -1 degenerate.err)"
[ "$(grep -c "zero-area triangles removed" degenerate.err)" = 1 ] ||
  fail "expected one warning: $(grep -i "zero-area\|warning" degenerate.err)"
[ -s degwork/input.obj ] || fail "the prepared input is not in the work folder"
ssq-quality -q degenerate.obj degenerate.quads.obj --require-valid -o /dev/null || fail "not valid against the input"
# Quiet, a stage's stderr goes to the work folder (stage-N.err, when not
# empty); when its failure stops the pipeline it is passed on, before the
# driver's own error. Here ssq-simplify, the first stage, fails.
mkdir fake
for tool in "$(dirname "$(command -v ssq-quadrangulate)")"/ssq-*; do ln -s "$tool" fake/; done
rm fake/ssq-quadrangulate fake/ssq-simplify
cp "$(command -v ssq-quadrangulate)" fake/
printf '#!/bin/sh\necho "ssq-simplify: error: simulated failure" >&2\nexit 70\n' >fake/ssq-simplify
chmod +x fake/ssq-simplify
status=0
fake/ssq-quadrangulate -q ellipsoid.obj -o failed.obj --keep failwork 2>failed.err || status=$?
[ $status -eq 70 ] || fail "a failed stage (status 70) made the driver exit $status"
[ "$(head -1 failed.err)" = "ssq-simplify: error: simulated failure" ] ||
  fail "the failed stage's stderr was not passed on: $(cat failed.err)"
tail -1 failed.err | grep -q "stage 'simplify to 1000 vertices' failed" || fail "driver: $(tail -1 failed.err)"
[ -s failwork/stage-1.err ] && [ ! -e failed.obj ] || fail "stage-1.err missing, or an output written"
# Candidates' warnings stay in the work folder.
! grep -q '^ssq-\(select\|relax\|remesh\|msc\|dual\): warning' far.err inside-out.err ||
  fail "a stage's warning reached a quiet driver's stderr"
# The ellipsoid is tessellated finer than its quads: nothing is bisected.
! grep -q ssq-bisect work600/commands.sh || fail "the ellipsoid was bisected"
# A torus of slivers (6 segments round the ring, edges 1.0 long where target
# quads are 0.3): bisected first, by default, the result measured against the input.
ssq-generate -q torus --major 6 --minor 40 -o ring.obj
ssq-quadrangulate -q ring.obj -o ring.quads.obj --keep ringwork 2>/dev/null || fail "ssq-quadrangulate on the ring failed"
grep -q "ssq-bisect .*ring.obj --max-edge" ringwork/commands.sh || fail "the ring was not bisected"
[ "$(grep -c '^v ' ringwork/bisected.obj)" -gt 240 ] || fail "bisected.obj has no new vertex"
jq -e '.valid and .input.vertices == 240 and .topology.genus == 1' ringwork/quality.json >/dev/null ||
  fail "ring: $(jq -c '[.valid, .failures, .input.vertices]' ringwork/quality.json)"
ssq-quadrangulate -q ring.obj -o ring.never.obj --bisect never --keep ringnever 2>/dev/null || fail "--bisect never failed"
! grep -q ssq-bisect ringnever/commands.sh || fail "--bisect never bisected"
expect_status 2 ssq-quadrangulate ring.obj -o x.obj --bisect sometimes
# A target beyond the lowest 80 pairs' reach (~140 patches at d = 8): the band
# search is repeated with more pairs, so the chosen band offers the patch count
# the target asks for (within the driver's 15 % shortfall).
ssq-quadrangulate -q ellipsoid.obj -o fine.obj --target-faces 9000 --candidates 4 --keep finework 2>/dev/null ||
  fail "ssq-quadrangulate --target-faces 9000 failed"
jq -e '.choice.patches >= 0.85 * .choice.target_patches' finework/band.json >/dev/null ||
  fail "the band offers $(jq -c .choice finework/band.json)"
echo "target 9000: band $(jq -c '[.choice.index, .choice.patches, .choice.target_patches]' finework/band.json)"
# Past the most pairs it may compute (--max-band-pairs), the band falls short;
# its eigenvalue scaled by the shortfall (Weyl's law: the patch count grows
# about linearly with the eigenvalue) is where the candidates are sought on the
# full mesh: near where the widened search above found the patch count wanted.
ssq-quadrangulate -q ellipsoid.obj -o capped.obj --target-faces 9000 --candidates 4 --max-band-pairs 81 --keep cappedwork \
  2>/dev/null || fail "ssq-quadrangulate --max-band-pairs 81 failed"
jq -e '.choice.patches < 0.85 * .choice.target_patches' cappedwork/band.json >/dev/null ||
  fail "81 pairs reach the target: $(jq -c .choice cappedwork/band.json)"
sigma=$(jq .sigma cappedwork/eigs.json)
jq -e --argjson sigma "$sigma" --slurpfile capped cappedwork/band.json '
    $sigma > $capped[0].choice.eigenvalue and ($sigma / .choice.eigenvalue - 1 | fabs) <= 0.15' finework/band.json >/dev/null ||
  fail "candidates sought at $sigma: band $(jq .choice.eigenvalue cappedwork/band.json), widened band $(jq .choice.eigenvalue finework/band.json)"
jq -e '.valid' cappedwork/quality.json >/dev/null || fail "extrapolated band: $(jq -c .failures cappedwork/quality.json)"
faces=$(grep -c '^f ' capped.obj)
python3 -c "import sys; sys.exit(0 if abs($faces - 9000) <= 0.15 * 9000 else 1)" || fail "--max-band-pairs 81 gave $faces faces"
echo "target 9000 within 81 pairs: band $(jq -c '[.choice.index, .choice.eigenvalue]' cappedwork/band.json), sought at $sigma, widened band $(jq .choice.eigenvalue finework/band.json), $faces faces"
# The last line says the result is valid; a driver that is not told --quiet says so.
# It gives the figures of quality.json (also in pipeline.json's result), and
# warns, naming where, exactly when the quads are more than 2 % of the
# diagonal from the input: not on the ellipsoid, but on a sphere with one
# vertex pulled out into a spike of six needles, at 300 quads.
ssq-quadrangulate ellipsoid.obj -o again.obj --target-faces 600 --keep againwork 2>driver.err || fail "ssq-quadrangulate failed"
tail -1 driver.err | grep -q "again.obj written (valid)" || fail "last line: $(tail -1 driver.err)"
ssq-generate -q sphere --subdivisions 3 -o sphere642.obj
awk '/^v / && !pulled { print "v", 2.5 * $2, 2.5 * $3, 2.5 * $4; pulled = 1; next } { print }' sphere642.obj >spike.obj
ssq-quadrangulate spike.obj -o spike.quads.obj --target-faces 300 --keep spikework 2>spike.err ||
  fail "ssq-quadrangulate on the spike failed"
for run in again:againwork:driver.err spike:spikework:spike.err; do
  IFS=: read -r name work log <<<"$run"
  jq -e --slurpfile q "$work/quality.json" '.result.quads == $q[0].quad.faces and
      .result.extraordinary_vertices == $q[0].valence.extraordinary and
      .result.hausdorff_relative == $q[0].distance.hausdorff_relative and .result.angle_sigma == $q[0].angles.sigma' \
    "$work/pipeline.json" >/dev/null || fail "$name: pipeline.json result $(jq -c .result "$work/pipeline.json")"
  expected=$(jq -r '"\(.quad.faces) quads, \(.valence.extraordinary) extraordinary vertices, angle sigma \(.angles.sigma * 100 | round / 100)"' "$work/quality.json")
  tail -1 "$log" | grep -q "$name.*obj written (valid): $expected" || fail "$name: last line $(tail -1 "$log"), not $expected"
  far=$(jq '.result.hausdorff_relative > 0.02' "$work/pipeline.json")
  warned=$(grep -q "the quads are up to .* % of the bounding-box diagonal from the input, at (" "$log" && echo true || echo false)
  [ "$far" = "$warned" ] || fail "$name: $(jq .result.hausdorff_relative "$work/pipeline.json") of the diagonal, warned: $warned"
  echo "$name: $(tail -1 "$log" | sed 's/.*written/written/')"
done
grep -q "spike.quads.obj: the quads are up to" spike.err || fail "the spike's result, $(jq .result.hausdorff_relative spikework/pipeline.json) of the diagonal, did not warn"
# The bundled mesh, simplified to 800 vertices to keep the sanitizer run short:
# the output is the least defective candidate, pipeline.json says whether it
# is valid, and --require-valid writes it exactly when it is.
ssq-simplify -q "$SSQ_SOURCE/tests/data/spot.obj" -n 800 -o spot.obj
ssq-quadrangulate -q spot.obj -o spot.quads.obj --keep spotwork 2>spot.err ||
  fail "ssq-quadrangulate on spot failed: $(tail -1 spot.err)"
[ -s spot.quads.obj ] || fail "no output for spot"
valid=$(jq -r .valid spotwork/pipeline.json)
if [ "$valid" = false ]; then
  grep -q "spot.quads.obj: the quad mesh is not valid" spot.err || fail "no warning for a result that is not valid"
fi
status=0
ssq-quadrangulate -q spot.obj -o strict.obj --require-valid 2>strict.err || status=$?
if [ "$valid" = true ]; then
  [ $status -eq 0 ] && cmp -s spot.quads.obj strict.obj || fail "--require-valid changed a valid result"
else
  [ $status -eq 1 ] || fail "--require-valid exited $status on a result that is not valid"
  [ ! -e strict.obj ] || fail "--require-valid wrote a result that is not valid"
  grep -q "gave a valid quad mesh" strict.err || fail "--require-valid: $(tail -1 strict.err)"
fi
echo "spot: valid $valid, --require-valid exit $status"
# Unless the result is valid and within 0.5 % of the input (which ends the
# search), no valid candidate tried that ranks as high otherwise has quads of
# a smaller angle sigma than the choice (tests/cli/driver_choice.py).
python3 "$SSQ_SOURCE/tests/cli/driver_choice.py" spotwork >/dev/null || fail "the choice among spot's candidates"
# A torus 20 times as wide as its tube has an axis-aligned grid of right
# angles: the first candidates' quasi-dual diamonds wind the grid lines round
# the tube (33° after fairing), so the search goes on to one running along it.
ssq-generate -q torus --major 200 --minor 12 --minor-radius 0.05 -o tube.obj
ssq-quadrangulate -q tube.obj -o tube.quads.obj --keep tubework 2>/dev/null || fail "ssq-quadrangulate on the thin torus failed"
jq -e '.valid and .angles.sigma <= 10 and .valence.extraordinary == 0' tubework/quality.json >/dev/null ||
  fail "thin torus: $(jq -c '[.valid, .angles.sigma, .valence.extraordinary]' tubework/quality.json)"
python3 "$SSQ_SOURCE/tests/cli/driver_choice.py" tubework >/dev/null || fail "the choice among the thin torus's candidates"
echo "thin torus: angle sigma $(jq .angles.sigma tubework/quality.json)"
# No candidate of a genus-8 surface is valid within 0.5 %: one 0.48 % away
# at 25.3° before fairing (17.5° after) ranks below one within 25° (0.74 %
# at 16.3°, then 5.4°).
ssq-generate -q genus --genus 8 -o genus8.obj
ssq-quadrangulate -q genus8.obj -o genus8.quads.obj --keep genus8work 2>/dev/null || fail "ssq-quadrangulate on genus 8 failed"
jq -e '.valid and .angles.sigma <= 10' genus8work/quality.json >/dev/null ||
  fail "genus 8: $(jq -c '[.valid, .angles.sigma, .distance.hausdorff_relative]' genus8work/quality.json)"
python3 "$SSQ_SOURCE/tests/cli/driver_choice.py" genus8work >/dev/null || fail "the choice among genus 8's candidates"
echo "genus 8: angle sigma $(jq .angles.sigma genus8work/quality.json)"
# --align: candidates in the ranking's order, the first valid one within
# 2 %, on target and settled taken (tests/cli/align_choice.py). On fandisk
# the least distorted candidate is not the one following y best, and none is
# within 0.5 %: without the trade of closeness for the direction, all 8 ran
# and the nearest was taken, whatever the direction.
ssq-quadrangulate -q ellipsoid.obj -o ellipsoid-z.obj --align 0,0,1 --keep alignz
python3 "$SSQ_SOURCE/tests/cli/align_choice.py" alignz >/dev/null || fail "the aligned choice along z"
if [ -d "${SSQ_SHARED:-}/meshes" ]; then
  ssq-quadrangulate -q "$SSQ_SHARED/meshes/fandisk.obj" -o fandisk-y.obj --align 0,1,0 --keep aligny
  python3 "$SSQ_SOURCE/tests/cli/align_choice.py" aligny >/dev/null || fail "the aligned choice on fandisk"
  echo "fandisk along y: alignment $(python3 "$SSQ_SOURCE/tests/cli/align_choice.py" aligny)"
fi
# commands.sh reproduces the result.
cp quads600.obj first.obj
sh work600/commands.sh 2>/dev/null || fail "work600/commands.sh failed"
cmp -s first.obj quads600.obj || fail "commands.sh did not reproduce the quad mesh"
no_leftovers
echo "quadrangulate: ok"
