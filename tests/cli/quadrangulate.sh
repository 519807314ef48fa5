#!/usr/bin/env bash
# The driver: --target-faces lands within ±15 % of the target, the result is
# a valid quad mesh, the kept work folder's commands.sh re-runs the stages to
# the same bytes, and pipeline.json records every stage.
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
# The last line says the result is valid; a driver that is not told --quiet says so.
ssq-quadrangulate ellipsoid.obj -o again.obj --target-faces 600 2>driver.err || fail "ssq-quadrangulate failed"
tail -1 driver.err | grep -q "again.obj written (valid)" || fail "last line: $(tail -1 driver.err)"
# commands.sh reproduces the result.
cp quads600.obj first.obj
sh work600/commands.sh 2>/dev/null || fail "work600/commands.sh failed"
cmp -s first.obj quads600.obj || fail "commands.sh did not reproduce the quad mesh"
no_leftovers
echo "quadrangulate: ok"
