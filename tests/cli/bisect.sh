#!/usr/bin/env bash
# ssq-bisect as a Unix filter: the same surface, no long edge left, refusals.
source "$(dirname "$0")/lib.sh"

# A torus of slivers: edges about 1.1 long round the ring, 0.04 round the tube.
ssq-generate torus --major 5 --minor 60 -o slivers.obj
ssq-bisect slivers.obj --max-edge 0.1 -o fine.obj 2> bisect.err
grep -q 'edges longer than 0.1 split: 300 -> ' bisect.err || fail "no summary: $(cat bisect.err)"
ssq-bisect --max-edge 0.1 - < slivers.obj > fine.stdin.obj
cmp -s fine.obj fine.stdin.obj || fail "stdin and file give different meshes"

# No edge longer than the length, the same surface (Hausdorff ~ 0), the same topology.
awk '/^v / { x[++n] = $2; y[n] = $3; z[n] = $4 }
     /^f / { for (i = 2; i <= 4; i++) { a = $i; b = (i < 4 ? $(i + 1) : $2);
               d = sqrt((x[a]-x[b])^2 + (y[a]-y[b])^2 + (z[a]-z[b])^2); if (d > m) m = d } }
     END { if (m > 0.1) { print m; exit 1 } }' fine.obj || fail "an edge is still longer than 0.1"
ssq-quality slivers.obj fine.obj --json -o same.json -q
jq -e '.distance.hausdorff_relative < 1e-9 and .topology.genus == 1 and .topology.euler_characteristic == 0' same.json \
  >/dev/null || fail "the surface moved or its topology changed: $(jq -c '[.distance, .topology]' same.json)"

# From a quad target: twice the edge of a square of area / F.
ssq-bisect slivers.obj --target-faces 2000 -o target.obj -q
ssq-bisect slivers.obj --target-faces 2000 --factor 4 -o coarser.obj -q
[ "$(grep -c '^v ' target.obj)" -gt "$(grep -c '^v ' coarser.obj)" ] || fail "--factor 4 did not split fewer edges"
[ "$(grep -c '^v ' coarser.obj)" -gt 300 ] || fail "--factor 4 split nothing"

# Nothing long: the mesh comes out as it went in.
ssq-generate sphere --subdivisions 2 -o sphere.obj
ssq-bisect sphere.obj --max-edge 10 -o same.obj -q
[ "$(grep -c '^v ' same.obj)" -eq "$(grep -c '^v ' sphere.obj)" ] || fail "a mesh without long edges changed"

# No length: ssq-quadrangulate's default target, 0.6 × 300 = 180 faces.
ssq-bisect slivers.obj -o default.obj -q
ssq-bisect slivers.obj --target-faces 180 -o default180.obj -q
cmp -s default.obj default180.obj || fail "the default length is not that of 180 target faces"

# A mesh with boundary, with the option: no edge longer, the boundary kept.
ssq-generate grid -n 6 -o grid.obj
expect_status 65 ssq-bisect grid.obj --max-edge 0.05 -o x.obj
ssq-bisect grid.obj --max-edge 0.05 --allow-boundary -o grid.fine.obj -q
[ "$(grep -c '^v ' grid.fine.obj)" -gt 36 ] || fail "the grid was not bisected"

# Refusals: both lengths, a bad length, a bad file.
expect_status 2 ssq-bisect slivers.obj --max-edge 1 --target-faces 10 -o x.obj
expect_status 2 ssq-bisect slivers.obj --max-edge -1 -o x.obj
printf 'v 0 0 0\nf 1 2 3\n' > broken.obj
expect_status 65 ssq-bisect broken.obj --max-edge 1 -o x.obj
grep -q 'broken.obj' "$WORK/stderr" || fail "the error does not name the file: $(cat "$WORK/stderr")"
[ ! -e x.obj ] || fail "a refused run wrote its output"
expect_status 74 ssq-bisect missing.obj --max-edge 1 -o x.obj
no_leftovers
echo "bisect: ok"
