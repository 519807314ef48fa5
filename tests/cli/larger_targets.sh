#!/usr/bin/env bash
# Larger targets: a genus-3 surface simplified to 240 vertices has, at the
# default target (0.6 quads per vertex: 144), no candidate whose quads are
# valid (flipped faces). The driver then runs itself again at twice the
# target, in target.288/ of the work folder, and takes that valid result; a
# target the user gives is kept, whatever the verdict.
source "$(dirname "$0")/lib.sh"

ssq-generate -q genus --genus 3 --resolution 4 -o genus3.obj
ssq-simplify -q genus3.obj -n 240 -o coarse.obj
ssq-quadrangulate -q coarse.obj -o own.obj --target-faces 144 --keep own 2>/dev/null ||
  fail "ssq-quadrangulate --target-faces 144 failed"
jq -e '.valid | not' own/quality.json >/dev/null || fail "the test needs an invalid result at 144 quads"
jq -e '.target_faces == 144 and (has("target_raised_from") | not)' own/pipeline.json >/dev/null ||
  fail "a given target was raised: $(jq -c '[.target_faces, .target_raised_from]' own/pipeline.json)"
! ls -d own/target.* >/dev/null 2>&1 || fail "a given target was tried larger: $(ls -d own/target.*)"

ssq-quadrangulate -q coarse.obj -o auto.obj --keep auto 2>/dev/null || fail "ssq-quadrangulate failed"
jq -e '.target_faces == 288 and .target_raised_from == 144 and .valid' auto/pipeline.json >/dev/null ||
  fail "the default target was not raised to a valid result: $(jq -c '[.target_faces, .target_raised_from, .valid]' auto/pipeline.json)"
jq -e '.valid and .topology.genus == 3' auto/quality.json >/dev/null ||
  fail "the result is not a valid genus-3 quad mesh: $(jq -c '[.failures, .topology.genus]' auto/quality.json)"
cmp -s auto.obj auto/target.288/quads.obj || fail "the output is not the run at 288 quads"
cmp -s auto/param.json auto/target.288/param.json || fail "param.json is not the run at 288 quads"
faces=$(grep -c '^f ' auto.obj)
python3 -c "import sys; sys.exit(0 if abs($faces - 288) <= 0.15 * 288 else 1)" || fail "$faces faces for 288"
# The nested run is a driver's folder like any: its choice follows the ranking.
python3 "$SSQ_SOURCE/tests/cli/driver_choice.py" auto/target.288 >/dev/null || fail "the choice at 288 quads"
no_leftovers
echo "larger_targets: ok"
