#!/usr/bin/env bash
# scripts/remesh.mk: one rule per stage with real file dependencies. A run
# makes every mesh's quad mesh and quality report; a second run does
# nothing; a new target reruns the band choice and what follows it, not the
# coarse spectrum; ALIGN reruns the selection on; a coarse tessellation is
# bisected first, as the driver does.
source "$(dirname "$0")/lib.sh"
command -v make >/dev/null || { echo "skipped: no make"; exit 77; }

mkdir meshes
make_ellipsoid meshes/ellipsoid.obj
# A torus of slivers: 6 segments round the ring, edges 1.0 long where the quads are 0.3.
ssq-generate -q torus --major 6 --minor 40 -o meshes/ring.obj
run_make() {
  make -f "$SSQ_SOURCE/scripts/remesh.mk" MESHES=meshes OUT=out SSQ_BIN="$SSQ_BIN" COARSE_VERTICES=600 BAND_PAIRS=41 \
    -j2 "$@"
}
run_make > first.log 2>&1 || fail "make failed: $(tail -5 first.log)"
for name in ellipsoid ring; do
  [ -s out/$name.quads.obj ] || fail "no out/$name.quads.obj"
  jq -e '.valid' out/$name/quality.json >/dev/null || fail "$name: $(jq -c .failures out/$name/quality.json)"
done
[ "$(grep -c '^v ' out/ellipsoid/surface.obj)" -eq 2562 ] || fail "the ellipsoid was bisected"
[ "$(grep -c '^v ' out/ring/surface.obj)" -gt 240 ] || fail "the ring was not bisected"
jq -e '.input.vertices == 240' out/ring/quality.json >/dev/null || fail "the ring's quality is not measured against its input"

run_make > second.log 2>&1 || fail "second make failed"
! grep -q 'ssq-' second.log || fail "an up-to-date tree reran: $(grep 'ssq-' second.log | head -3)"

cp out/ellipsoid/coarse.eigs.json coarse.before
run_make TARGET_FACES=400 > third.log 2>&1 || fail "make TARGET_FACES=400 failed: $(tail -5 third.log)"
grep -q 'ssq-band out/ellipsoid/coarse.obj' third.log || fail "a new target did not rerun the band choice"
grep -q 'ssq-remesh out/ellipsoid/surface.obj' third.log || fail "a new target did not rerun the remesh"
! grep -q 'ssq-simplify out/ellipsoid/' third.log || fail "a new target reran the simplification of an unchanged surface"
! grep -q 'ssq-eigs out/ellipsoid/coarse.L.mtx' third.log || fail "a new target reran the coarse spectrum"
faces=$(grep -c '^f ' out/ellipsoid.quads.obj)
python3 -c "import sys; sys.exit(0 if abs($faces - 400) <= 0.15 * 400 else 1)" || fail "TARGET_FACES=400 gave $faces faces"

# A direction reruns the selection and what follows it, not the spectra.
run_make TARGET_FACES=400 ALIGN=1,0,0 > fourth.log 2>&1 || fail "make ALIGN=1,0,0 failed: $(tail -5 fourth.log)"
grep -q 'ssq-select out/ellipsoid/surface.obj' fourth.log && grep -q -- '--align 1,0,0' fourth.log ||
  fail "ALIGN did not rerun the selection"
grep -q 'ssq-remesh out/ellipsoid/surface.obj' fourth.log || fail "ALIGN did not rerun the remesh"
! grep -q 'ssq-eigs' fourth.log || fail "ALIGN reran a spectrum"
jq -e '.winner.alignment > 0' out/ellipsoid/select.json >/dev/null || fail "ALIGN: no alignment measured"
no_leftovers
echo "makefile: ok"
