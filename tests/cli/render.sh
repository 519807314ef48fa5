#!/usr/bin/env bash
# ssq-render end to end: every layer from real stage outputs, determinism,
# stdout, quads, the spectrum plot, and refusals (exit status, no output file).
source "$(dirname "$0")/lib.sh"

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$1 is not a PNG"; }
# PNG colour type (IHDR byte 25): 2 = RGB, 6 = RGBA.
color_type() { od -An -tu1 -j25 -N1 "$1" | tr -d ' '; }

ssq-generate sphere --subdivisions 3 -o sphere.obj
ssq-generate sphere --subdivisions 2 -o other.obj
ssq-laplace sphere.obj --mass M.mtx -o L.mtx
ssq-eigs L.mtx --mass M.mtx -k 6 -o E.json -q
ssq-eigs L.mtx --mass M.mtx -k 6 -o E.bin -q
ssq-laplace other.obj --mass M2.mtx -o L2.mtx
ssq-eigs L2.mtx --mass M2.mtx -k 6 -o E2.json -q
fingerprint=$(sed -n 's/^%ssq fingerprint=//p' L.mtx)
other_fingerprint=$(sed -n 's/^%ssq fingerprint=//p' L2.mtx)
nv=$(grep -c '^v ' sphere.obj)

# An eigenfunction with isolines; the same bytes twice, from the JSON and the binary eigen file, and on stdout.
ssq-render sphere.obj --scalar E.json --vector 3 --isolines 7 --size 320x240 -o a.png
is_png a.png
[ "$(color_type a.png)" = 2 ] || fail "opaque picture is not RGB"
ssq-render sphere.obj --scalar E.json --vector 3 --isolines 7 --size 320x240 -o b.png
cmp -s a.png b.png || fail "two runs differ"
ssq-render sphere.obj --scalar E.bin --vector 3 --isolines 7 --size 320x240 -o c.png
cmp -s a.png c.png || fail "binary and JSON eigen files give different pictures"
ssq-render sphere.obj --scalar E.json --vector 3 --isolines 7 --size 320x240 -o - > d.png
cmp -s a.png d.png || fail "stdout differs from the file"
ssq-render - --scalar E.json --vector 3 --isolines 7 --size 320x240 -o e.png < sphere.obj
cmp -s a.png e.png || fail "mesh from stdin gives another picture"
ssq-render sphere.obj --scalar E.json --vector 4 --size 320x240 -o f.png
! cmp -s a.png f.png || fail "another eigenvector gives the same picture"

# A value list, a contact sheet, a transparent background, the wireframe.
awk '/^v / {print ($3 > 0) ? 1 : 0}' sphere.obj > halves.txt
ssq-render sphere.obj --scalar halves.txt --views 4 --wire --background transparent --size 400x400 -o sheet.png
is_png sheet.png
[ "$(color_type sheet.png)" = 6 ] || fail "transparent picture is not RGBA"

# A complex: three nodes on the first face of the mesh, two arcs along its edges.
read -r _ a b c < <(grep -m1 '^f ' sphere.obj | sed 's,/[^ ]*,,g')
a=$((a - 1)); b=$((b - 1)); c=$((c - 1))
write_complex() {  # FINGERPRINT FILE
  {
    printf '{"format":"ssq-complex","version":1,"generator":{"tool":"render.sh"},'
    printf '"mesh_fingerprint":"%s","mesh_vertices":%d,"kind":"primal",' "$1" "$nv"
    printf '"nodes":[{"vertex":%d,"type":"max"},{"vertex":%d,"type":"saddle"},{"vertex":%d,"type":"min"}],' "$a" "$b" "$c"
    printf '"arcs":[{"nodes":[1,0],"path":[%d,%d]},{"nodes":[1,2],"path":[%d,%d]}],"patches":[],' "$b" "$a" "$b" "$c"
    printf '"vertex_patch":['
    awk -v n="$nv" -v a="$a" -v b="$b" -v c="$c" 'BEGIN {for (i = 0; i < n; i++) printf "%s%d", (i ? "," : ""), (i == a || i == b || i == c) ? -1 : i % 3}'
    printf ']}\n'
  } > "$2"
}
write_complex "$fingerprint" C.json
write_complex "$other_fingerprint" C_other.json
ssq-render sphere.obj --scalar E.json --vector 3 --complex C.json --size 300x300 -o complex.png
is_png complex.png
ssq-render sphere.obj --complex C.json --size 300x300 -o patches.png
! cmp -s complex.png patches.png || fail "the scalar layer changed nothing"

# A parameterization document (its final schema is the relaxation stage's; the reader takes vertex_patch and uv).
write_param() {  # FINGERPRINT FILE
  {
    printf '{"format":"ssq-param","version":1,"mesh_fingerprint":"%s","vertex_patch":[' "$1"
    awk '/^v / {printf "%s%d", (n++ ? "," : ""), ($4 > 0) ? 0 : 1}' sphere.obj
    printf '],"uv":['
    awk '/^v / {printf "%s[%.6f,%.6f]", (n++ ? "," : ""), $2, $3}' sphere.obj
    printf ']}\n'
  } > "$2"
}
write_param "$fingerprint" P.json
write_param "$other_fingerprint" P_other.json
ssq-render sphere.obj --param P.json --complex C.json --checker 4 --size 300x300 -o param.png
is_png param.png

# A quad mesh: polygons are accepted and drawn with their own edges.
cat > cube.obj <<'OBJ'
v -1 -1 -1
v 1 -1 -1
v -1 1 -1
v 1 1 -1
v -1 -1 1
v 1 -1 1
v -1 1 1
v 1 1 1
f 1 5 7 3
f 2 4 8 6
f 1 2 6 5
f 3 7 8 4
f 1 3 4 2
f 5 6 8 7
OBJ
ssq-render cube.obj --wire --size 200x200 -o cube.png
is_png cube.png
# A close-up of one corner: a different picture of the same mesh.
ssq-render cube.obj --wire --size 200x200 --focus 1,1,1,0.5 -o corner.png
is_png corner.png
! cmp -s cube.png corner.png || fail "--focus changed nothing"

# The spectrum plot, alone and with critical-point counts.
ssq-render --spectrum E.json -o spectrum.svg
grep -q '<svg' spectrum.svg || fail "no SVG"
[ "$(grep -c '<circle' spectrum.svg)" = 6 ] || fail "not one point per eigenvalue"
printf 'index,eigenvalue,critical_points\n0,0,2\n1,2,6\n2,2,6\n3,2,6\n4,6,10\n5,6,14\n' > bands.csv
ssq-render --spectrum E.json --counts bands.csv -o spectrum2.svg
[ "$(grep -c '<polyline' spectrum2.svg)" = 2 ] || fail "counts panel missing"
ssq-render --spectrum bands.csv --size 500x300 -o spectrum.png
is_png spectrum.png
ssq-render --spectrum E.json --format svg -o - | grep -q '<svg' || fail "SVG on stdout"
printf 'index,eigenvalue,mass_adjusted_eigenvalue,critical_points\n1,2,0.5,4\n2,6,1.5,6\n' > coarse.csv
ssq-render --spectrum coarse.csv --mass-adjusted -o adjusted.svg
grep -q '>mass-adjusted eigenvalue<' adjusted.svg || fail "--mass-adjusted not labelled"

# Refusals: exit status, one message, nothing on stdout, no output file.
refuse() {  # CODE args...
  local code=$1; shift
  rm -f out.png
  expect_status "$code" ssq-render "$@" -o out.png
  [ ! -e out.png ] || fail "'ssq-render $*' left out.png behind"
}
refuse 65 sphere.obj --complex C_other.json
refuse 65 sphere.obj --scalar E2.json --vector 1
refuse 65 sphere.obj --param P_other.json
refuse 65 other.obj --complex C.json
refuse 65 sphere.obj --scalar E.json --vector 6
head -n 10 halves.txt > short.txt
refuse 65 sphere.obj --scalar short.txt
echo '{"format":"ssq-complex","version":1}' > truncated.json
refuse 65 sphere.obj --complex truncated.json
echo 'not json' > garbage.json
refuse 65 sphere.obj --param garbage.json
refuse 74 sphere.obj --complex missing.json
refuse 74 sphere.obj --scalar missing.txt
refuse 74 missing.obj
refuse 2 sphere.obj --scalar E.json
refuse 2 sphere.obj --scalar halves.txt --vector 2
refuse 2 sphere.obj --vector 2
refuse 2 sphere.obj --size 12by7
refuse 2 sphere.obj --views 3
refuse 2 sphere.obj --view 30
refuse 2 sphere.obj --background mauve
refuse 2 sphere.obj --views 4 --view 10,10
refuse 2 sphere.obj --focus 0,0,0
refuse 2 sphere.obj --focus 0,0,0,-1
refuse 2 sphere.obj --focus 5,5,5,0.1
refuse 2 --spectrum E.json sphere.obj
refuse 2 sphere.obj --format svg
echo 'index,eigenvalue' > empty.csv
refuse 65 --spectrum empty.csv
refuse 65 --spectrum E.json --mass-adjusted
refuse 2 sphere.obj --mass-adjusted
no_leftovers
echo "render: ok"
