#!/usr/bin/env bash
# ssq-laplace as a Unix filter: stdin/stdout, files, formats, metadata.
source "$(dirname "$0")/lib.sh"

ssq-generate torus --major 16 --minor 10 -o torus.obj
ssq-generate torus --major 16 --minor 10 -o torus.ply

ssq-laplace torus.obj -o L.mtx --mass M.mtx
ssq-laplace - < torus.obj > L.stdin.mtx
ssq-laplace --format ply - < torus.ply > L.ply.mtx
ssq-laplace torus.ply -q > L.q.mtx 2> quiet.err
[ ! -s quiet.err ] || fail "--quiet still printed: $(cat quiet.err)"

# The torus as ASCII STL (every triangle's corners written apart, welded on
# reading): the same operator, its vertices numbered in order of appearance.
awk '/^v / {v[++n] = $2 " " $3 " " $4} /^f / {print "facet normal 0 0 0\nouter loop"; for (k = 2; k <= 4; ++k) print "vertex " v[$k]; print "endloop\nendfacet"}
     BEGIN {print "solid torus"} END {print "endsolid torus"}' torus.obj >torus.stl
ssq-laplace torus.stl -o L.stl.mtx
grep -q '^%ssq vertices=160$' L.stl.mtx || fail "the STL torus was not welded to 160 vertices"
entries() { grep -v '^%' "$1" | tail -n +2 | awk '{print $3}' | sort; }
diff <(entries L.mtx) <(entries L.stl.mtx) >/dev/null || fail "the STL torus has another operator"

# Zero-area triangles are removed, with one warning, the surface unchanged: a
# side of the torus split at its own first corner (two needles) collapses back
# into the torus, the same operator; split at its midpoint on one side only (a
# cap), the cap's side is flipped: one vertex more.
python3 "$SSQ_SOURCE/tests/cli/split_side.py" torus.obj needles.obj needle
ssq-laplace needles.obj -o L.needles.mtx 2>needles.err || fail "ssq-laplace refused the needles: $(cat needles.err)"
grep -q "needles.obj: 2 zero-area triangles removed (0 edge flips, 1 collapses of coincident corners)" needles.err ||
  fail "needles: $(cat needles.err)"
diff <(entries L.mtx) <(entries L.needles.mtx) >/dev/null || fail "the needles did not collapse back into the torus"
python3 "$SSQ_SOURCE/tests/cli/split_side.py" torus.obj cap.obj cap
ssq-laplace cap.obj -o L.cap.mtx 2>cap.err || fail "ssq-laplace refused the cap: $(cat cap.err)"
grep -q "cap.obj: 1 zero-area triangle removed (1 edge flips, 0 collapses" cap.err || fail "cap: $(cat cap.err)"
grep -q '^%ssq vertices=161$' L.cap.mtx || fail "the capped torus lost or gained a vertex"

# The torus as an unwelded OBJ (each face with its own corners, as some
# exporters write them): open along every edge, closed once welded, so welded
# with a warning: the same operator.
awk '/^v / {v[++n] = $0} /^f / {for (k = 2; k <= 4; ++k) print v[$k]; m += 3; print "f", m - 2, m - 1, m > "faces.tmp"}' torus.obj >unwelded.obj
cat faces.tmp >>unwelded.obj
ssq-laplace unwelded.obj -o L.unwelded.mtx 2>unwelded.err || fail "ssq-laplace refused the unwelded torus: $(cat unwelded.err)"
grep -q "unwelded.obj: the surface is closed once its 800 vertices at another's position are welded" unwelded.err ||
  fail "unwelded: $(cat unwelded.err)"
diff <(entries L.mtx) <(entries L.unwelded.mtx) >/dev/null || fail "the unwelded torus has another operator"

# A face written twice is read once: the torus's operator.
{ cat torus.obj; grep '^f ' torus.obj | head -1; } >twice.obj
ssq-laplace twice.obj -o L.twice.mtx 2>twice.err || fail "ssq-laplace refused a face written twice: $(cat twice.err)"
grep -q "twice.obj: dropped 1 faces on the same three vertices as another" twice.err || fail "twice: $(cat twice.err)"
diff <(entries L.mtx) <(entries L.twice.mtx) >/dev/null || fail "a face written twice changed the operator"

# Same matrix whichever way the mesh arrives (only the %ssq source line differs).
strip() { grep -v '^%ssq source=' "$1"; }
diff <(strip L.mtx) <(strip L.stdin.mtx) >/dev/null || fail "stdin and file give different matrices"
diff <(strip L.mtx) <(strip L.ply.mtx) >/dev/null || fail "PLY and OBJ give different matrices"

head -1 L.mtx | grep -q '^%%MatrixMarket matrix coordinate real symmetric$' || fail "not symmetric coordinate"
grep -q '^%ssq kind=stiffness$' L.mtx || fail "no kind metadata"
grep -q '^%ssq kind=mass$' M.mtx || fail "mass has no kind metadata"
grep -q '^%ssq fingerprint=fnv1a64:[0-9a-f]\{16\}$' L.mtx || fail "no fingerprint"
[ "$(grep '^%ssq fingerprint' L.mtx)" = "$(grep '^%ssq fingerprint' M.mtx)" ] || fail "L and M fingerprints differ"
grep -q '^160 160 ' L.mtx || fail "wrong size line: $(grep -v '^%' L.mtx | head -1)"

# Row sums vanish (L·1 = 0) and the mass sums to the area of the torus (4π²Rr, minus sampling error).
awk '!/^%/ && NF==3 && !size {size=1; next} !/^%/ && NF==3 {s[$1]+=$3; if ($1!=$2) s[$2]+=$3}
     END {for (i in s) if (s[i] > 1e-9 || s[i] < -1e-9) {print "row", i, s[i]; exit 1}}' L.mtx || fail "L·1 ≠ 0"
area=$(awk '!/^%/ && NF==3 && !size {size=1; next} !/^%/ {a+=$3} END {printf "%.6f", a}' M.mtx)
awk -v a="$area" 'BEGIN {exact = 4*3.14159265358979*3.14159265358979*1.0*0.35; if (a < 0.95*exact || a > exact) exit 1}' ||
  fail "mass sum $area is not the torus area"

# Graph weights pair with the degree mass.
ssq-laplace torus.obj --weights graph --mass D.mtx -o G.mtx
grep -q '^%ssq mass_type=degree$' D.mtx || fail "graph weights did not default to the degree mass"
awk '!/^%/ && NF==3 && !size {size=1; next} !/^%/ && $1==$2 && $3 != 6 {exit 1}' G.mtx || fail "graph diagonal is not the valence"

# Intrinsic Delaunay weights: recorded, and none negative (no positive off-diagonal entry)
# where the mesh's own cotangent weights are: a fan whose edge to (2, 0) faces two angles of 169°.
printf 'v 0 0 0\nv 2 0 0\nv 1 0.1 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 1 -0.1 0\n' >fan.obj
printf 'f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 6\nf 1 6 7\nf 1 7 2\n' >>fan.obj
positive_off_diagonals() { awk '!/^%/ && NF==3 && !size {size=1; next} !/^%/ && $1!=$2 && $3 > 1e-12 {n++} END {print n+0}' "$1"; }
ssq-laplace fan.obj --allow-boundary -o C.mtx
ssq-laplace fan.obj --allow-boundary --weights intrinsic -o I.mtx
grep -q '^%ssq weights=intrinsic$' I.mtx || fail "intrinsic weights not recorded"
[ "$(positive_off_diagonals C.mtx)" -gt 0 ] || fail "the fan has no negative cotangent weight to remove"
[ "$(positive_off_diagonals I.mtx)" = 0 ] || fail "intrinsic Delaunay weights are negative: $(positive_off_diagonals I.mtx)"

# Feature shift: detected vertices get σ on the diagonal.
ssq-generate genus --genus 0 --resolution 3 -o box.obj
ssq-laplace box.obj --feature-angle 30 --feature-shift 2.5 -o F.mtx
grep -q '^%ssq feature_shift=2.5' F.mtx || fail "feature shift not recorded"
grep -q '^%ssq feature_vertices=0$' F.mtx && fail "no feature vertex detected on the rounded box"

# A Neumann grid needs the option.
ssq-generate grid -n 15 -o grid.obj
expect_status 65 ssq-laplace grid.obj -o out.mtx
ssq-laplace grid.obj --allow-boundary -o grid.mtx
no_leftovers
echo "laplace: ok"
