#!/usr/bin/env bash
# Stretch-minimizing charts: ssq-relax --stretch-rounds lowers the L2 stretch
# it reports, and the driver's second try of its choice with them is taken
# only by its rule (valid, on target, nearer the input, angle sigma at most
# 1 degree worse) — on a 3:1:1 ellipsoid, whose conformal charts squeeze the
# ends, it is, and it more than halves the Hausdorff distance.
source "$(dirname "$0")/lib.sh"

ssq-generate -q sphere --subdivisions 3 -o round.obj
awk '/^v / { printf "v %.17g %.17g %.17g\n", 3 * $2, $3, $4; next } { print }' round.obj >long.obj

ssq-quadrangulate -q long.obj -o long.quads.obj --keep work 2>/dev/null || fail "ssq-quadrangulate failed"
jq -e '.valid and .stretched' work/pipeline.json >/dev/null || fail "stretch not taken: $(jq -c '[.valid, .stretched]' work/pipeline.json)"
cmp -s work/quads.stretched.obj long.quads.obj || fail "the output is not the stretched quads"
figures() { jq -r '"\(.distance.hausdorff_relative) \(.angles.sigma) \(.valid)"' "$1"; }
read -r h_harmonic s_harmonic _ < <(figures work/quality.harmonic.json)
read -r h_stretched s_stretched valid < <(figures work/quality.json)
echo "harmonic: Hausdorff $h_harmonic, sigma $s_harmonic; stretched: $h_stretched, $s_stretched"
[ "$valid" = true ] || fail "the stretched result is not valid"
python3 -c "import sys; sys.exit(0 if $h_stretched < 0.5 * $h_harmonic and $s_stretched <= $s_harmonic + 1 else 1)" ||
  fail "stretched: Hausdorff $h_stretched, sigma $s_stretched against $h_harmonic, $s_harmonic"
jq -e '.stretch.rounds >= 1 and .stretch.after < .stretch.before' work/param.json >/dev/null ||
  fail "param.json's stretch: $(jq -c .stretch work/param.json)"

# Without the second try: the harmonic result, the same as the first run's.
ssq-quadrangulate -q long.obj -o harmonic.obj --stretch-rounds 0 --keep plain 2>/dev/null || fail "--stretch-rounds 0 failed"
jq -e '.stretched == false' plain/pipeline.json >/dev/null || fail "--stretch-rounds 0 stretched"
[ ! -e plain/param.stretched.json ] || fail "--stretch-rounds 0 relaxed a second time"
cmp -s plain/quads.obj work/quads.obj || fail "the harmonic result differs between the runs"
jq -e '.stretch.rounds == 0 and .stretch.after == .stretch.before' plain/param.json >/dev/null ||
  fail "harmonic param.json's stretch: $(jq -c .stretch plain/param.json)"

# ssq-relax on its own: the rounds it keeps lower the stretch it reports.
complex=$(grep -o 'ssq-relax [^ ]* [^ ]*' work/commands.sh | tail -1 | awk '{print $3}')
ssq-relax -q long.obj "$complex" --best-effort --stretch-rounds 2 -o relaxed.json || fail "ssq-relax --stretch-rounds failed"
jq -e '.stretch.rounds >= 1 and .stretch.rounds <= 2 and .stretch.after < .stretch.before and .generator.parameters.stretch_rounds == 2' \
  relaxed.json >/dev/null || fail "ssq-relax's stretch: $(jq -c '[.stretch, .generator]' relaxed.json)"
expect_status 2 ssq-relax long.obj "$complex" --stretch-rounds -1
expect_status 2 ssq-quadrangulate long.obj -o x.obj --stretch-rounds 101
[ ! -e x.obj ] || fail "a refused run wrote its output"
echo "ok"
