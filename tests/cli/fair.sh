#!/usr/bin/env bash
# ssq-fair: ssq-remesh's repair, fitting, fairing and offset on any quad mesh lying on
# its surface. The raw §5.3 samples of ssq-remesh --smooth 0 --fit 0 --fair 0 --offset 0,
# through ssq-fair, must be byte-identical to ssq-remesh with its defaults;
# fairing alone must keep the faces (connectivity) and validity, and lower
# the angle sigma; bad inputs are refused with nothing written.
source "$(dirname "$0")/lib.sh"

make_ellipsoid ellipsoid.obj
ssq-laplace -q ellipsoid.obj --mass M.mtx -o L.mtx
ssq-eigs -q L.mtx --mass M.mtx -k 18 -o ellipsoid.eigs
ssq-msc -q ellipsoid.obj ellipsoid.eigs --vector 15 -o p.json
ssq-dual -q ellipsoid.obj p.json -o d.json
ssq-relax -q ellipsoid.obj d.json -o param.json
ssq-remesh -q ellipsoid.obj param.json -d 8 -o remeshed.obj
ssq-remesh -q ellipsoid.obj param.json -d 8 --smooth 0 --fit 0 --fair 0 --offset 0 -o raw.obj
ssq-fair ellipsoid.obj raw.obj -o finished.obj 2>fair.err
cmp -s remeshed.obj finished.obj || fail "ssq-fair on the raw samples differs from ssq-remesh's defaults"
grep -q '^ssq-fair: fairing: corner angles ' fair.err || fail "no fairing summary: $(cat fair.err)"
ssq-fair -q ellipsoid.obj - < raw.obj > finished.stdin.obj
cmp -s finished.obj finished.stdin.obj || fail "stdin and file give different meshes"

# Fairing and the offset only, on quads already repaired and fitted (as ssq-quadrangulate does).
ssq-remesh -q ellipsoid.obj param.json -d 8 --fair 0 --offset 0 -o unfaired.obj
ssq-fair -q ellipsoid.obj unfaired.obj --smooth 0 --fit 0 --threads 1 -o faired.1.obj
ssq-fair -q ellipsoid.obj unfaired.obj --smooth 0 --fit 0 --threads 2 -o faired.2.obj
cmp -s faired.1.obj faired.2.obj || fail "the result depends on the thread count"
cmp -s faired.1.obj remeshed.obj || fail "fairing the unfaired remesh differs from ssq-remesh's defaults"
diff <(grep '^f ' unfaired.obj) <(grep '^f ' faired.1.obj) >/dev/null || fail "fairing changed the faces"
ssq-quality -q ellipsoid.obj unfaired.obj --json -o unfaired.json
ssq-quality -q ellipsoid.obj faired.1.obj --json -o faired.json
jq -e -n --slurpfile u unfaired.json --slurpfile f faired.json \
  '$f[0].valid and $f[0].angles.sigma < $u[0].angles.sigma' >/dev/null ||
  fail "fairing did not lower sigma on a valid mesh: $(jq -c '[.valid, .angles.sigma]' unfaired.json faired.json)"

# Refusals: a triangle mesh as quads, both inputs on stdin, a bad count, missing files.
expect_status 65 ssq-fair ellipsoid.obj ellipsoid.obj -o x.obj
grep -q 'ellipsoid.obj: face 1 has 3 vertices' "$WORK/stderr" || fail "the error does not say why: $(cat "$WORK/stderr")"
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3 9\n' > broken.obj
expect_status 65 ssq-fair ellipsoid.obj broken.obj -o x.obj
grep -q 'broken.obj' "$WORK/stderr" || fail "the error does not name the file: $(cat "$WORK/stderr")"
expect_status 2 ssq-fair - - -o x.obj
expect_status 2 ssq-fair ellipsoid.obj raw.obj --fair -1 -o x.obj
expect_status 74 ssq-fair ellipsoid.obj missing.obj -o x.obj
expect_status 74 ssq-fair missing.obj raw.obj -o x.obj
[ ! -e x.obj ] || fail "a refused run wrote its output"
no_leftovers
echo "fair: ok"
