#!/usr/bin/env bash
# Layouts of smaller patches: at a coarse target too few patches leave a
# protrusion inside one patch, whose chart squeezes it into a few quads far
# from the input. The bundled spot at 700 quads: with --smaller-layouts 0 the
# result is valid but a leg is cut (3 % of the diagonal away); by default
# the driver goes on to 5 x 5 quads per patch, in a folder of its own, whose
# valid result within 2 % ends the search before 3 x 3. The
# choice is never farther from the input, by a step of remoteness, than any
# valid candidate of any layout, and a search that ends at the first layout
# makes no other; a layout asking for the patches the one before did is
# skipped; one that misses only the target is followed by a layout between.
source "$(dirname "$0")/lib.sh"

spot="$SSQ_SOURCE/tests/data/spot.obj"
ssq-quadrangulate -q "$spot" -o one.obj --target-faces 700 --smaller-layouts 0 --keep one 2>/dev/null ||
  fail "ssq-quadrangulate --smaller-layouts 0 failed"
ssq-quadrangulate -q "$spot" -o all.obj --target-faces 700 --keep all 2>/dev/null || fail "ssq-quadrangulate failed"
! ls -d one/layout.* >/dev/null 2>&1 || fail "--smaller-layouts 0 tried another layout"
[ "$(jq .density one/pipeline.json)" = 8 ] || fail "--smaller-layouts 0: density $(jq .density one/pipeline.json)"
[ -d all/layout.5 ] || fail "the smaller layout was not tried: $(ls all)"
[ ! -e all/layout.3 ] || fail "3 x 3 was tried after an acceptable result at 5 x 5"
jq -e '.valid and .distance.hausdorff_relative > 0.02' one/quality.json >/dev/null ||
  fail "the first layout alone: $(jq -c '[.valid, .distance.hausdorff_relative]' one/quality.json)"
jq -e '.valid and .distance.hausdorff_relative <= 0.02' all/quality.json >/dev/null ||
  fail "with smaller layouts: $(jq -c '[.valid, .distance.hausdorff_relative]' all/quality.json)"
density=$(jq .density all/pipeline.json)
[ "$density" = 5 ] || fail "pipeline.json records density $density"
faces=$(grep -c '^f ' all.obj)
python3 -c "import sys; sys.exit(0 if abs($faces - 700) <= 105 else 1)" || fail "$faces faces for a target of 700"
# grid_density is the output's N x N per patch of the relaxed complex, whatever the layout asked for.
grid=$(jq .grid_density all/pipeline.json)
patches=$(jq '.complex.patches | length' all/param.json)
[ $((grid * grid * patches)) = "$faces" ] || fail "grid_density $grid x $grid x $patches patches is not $faces quads"

# The choice is never a step farther from the input than any valid candidate of any layout.
python3 "$SSQ_SOURCE/tests/cli/driver_choice.py" all >/dev/null || fail "the choice among the layouts' candidates"

# A search that ends at its first layout (valid, within 2 %, on target) tries no other.
make_ellipsoid ellipsoid.obj
ssq-quadrangulate -q ellipsoid.obj -o e.obj --target-faces 600 --keep e 2>/dev/null || fail "ssq-quadrangulate failed"
jq -e '.valid and .distance.hausdorff_relative <= 0.01' e/quality.json >/dev/null || fail "ellipsoid: not within 1 %"
! ls -d e/layout.* >/dev/null 2>&1 || fail "the ellipsoid's search went on after a final result"
# A genus-8 surface's patch target is raised as far as 5 x 5 quads per patch
# allow, so its 5 x 5 layout asks for what the 8 x 8 one did: it is skipped
# and 3 x 3 is tried (before, the search stopped there, 2.8 % away).
ssq-generate -q genus --genus 8 --resolution 4 -o genus8.obj
ssq-quadrangulate genus8.obj -o genus8.quads.obj --keep genus8 2>genus8.err || fail "ssq-quadrangulate on genus 8 failed"
grep -q "the 5×5 layout asks for the same [0-9]* patches as the one before: trying 3×3" genus8.err ||
  fail "genus 8: the 5 x 5 layout was not skipped: $(grep 'layout\|trying' genus8.err)"
[ ! -e genus8/layout.5/select.json ] && [ -e genus8/layout.3/select.json ] || fail "genus 8: layouts $(ls -d genus8/layout.*)"
jq -e '.valid and .distance.hausdorff_relative <= 0.02' genus8/quality.json >/dev/null ||
  fail "genus 8: $(jq -c '[.valid, .distance.hausdorff_relative]' genus8/quality.json)"
python3 "$SSQ_SOURCE/tests/cli/driver_choice.py" genus8 >/dev/null || fail "the choice among genus 8's layouts"
# A valid result within 2 % that misses only the target (its patch count
# between two grids') is followed by a layout between its own and the next:
# spot simplified to 976 vertices, 586 quads wanted, had 704 from 44 patches
# at 4 x 4 of its 3 x 3 layout (9 would be 396); the 4 x 4 layout's are on target.
ssq-simplify -q "$spot" -n 976 -o spot976.obj
ssq-quadrangulate spot976.obj -o spot976.quads.obj --keep spot976 2>spot976.err || fail "ssq-quadrangulate on spot976 failed"
grep -q "quads, not within 15 % of 586: trying 4×4" spot976.err ||
  fail "spot976: no layout between: $(grep 'trying' spot976.err)"
[ -e spot976/layout.4/select.json ] || fail "spot976: layouts $(ls -d spot976/layout.*)"
faces=$(grep -c '^f ' spot976.quads.obj)
python3 -c "import sys; sys.exit(0 if abs($faces - 586) <= 0.15 * 586 else 1)" || fail "spot976: $faces faces for 586"
jq -e '.valid and .distance.hausdorff_relative <= 0.02' spot976/quality.json >/dev/null ||
  fail "spot976: $(jq -c '[.valid, .distance.hausdorff_relative]' spot976/quality.json)"
[ "$(jq .density spot976/pipeline.json)" = 4 ] || fail "spot976: density $(jq .density spot976/pipeline.json)"
python3 "$SSQ_SOURCE/tests/cli/driver_choice.py" spot976 >/dev/null || fail "the choice among spot976's layouts"
# commands.sh re-runs every layout to the same bytes.
cp all.obj first.obj
sh all/commands.sh 2>/dev/null || fail "commands.sh failed"
cmp -s first.obj all.obj || fail "commands.sh did not reproduce the quad mesh"
expect_status 2 ssq-quadrangulate "$spot" -o x.obj --smaller-layouts 5
no_leftovers
echo "layouts: first $(jq .distance.hausdorff_relative one/quality.json), chosen $(jq .distance.hausdorff_relative all/quality.json) at density $density"
