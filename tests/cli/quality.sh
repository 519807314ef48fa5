#!/usr/bin/env bash
# ssq-quality: Table 2 figures and checks of quad meshes with known answers,
# text and JSON reports, --require-valid, stdin, determinism, refused inputs.
source "$(dirname "$0")/lib.sh"

# quad_torus NMAJOR NMINOR: a torus of revolution (R = 1, r = 0.35) as an outward grid of quads.
quad_torus() {
  awk -v N="$1" -v M="$2" 'BEGIN {
    pi = atan2(0, -1)
    for (i = 0; i < N; i++) for (j = 0; j < M; j++) {
      t = 2 * pi * i / N; p = 2 * pi * j / M; ring = 1 + 0.35 * cos(p)
      printf "v %.17g %.17g %.17g\n", ring * cos(t), ring * sin(t), 0.35 * sin(p)
    }
    for (i = 0; i < N; i++) for (j = 0; j < M; j++)
      printf "f %d %d %d %d\n", i*M + j + 1, ((i+1)%N)*M + j + 1, ((i+1)%N)*M + (j+1)%M + 1, i*M + (j+1)%M + 1
  }'
}

# cube_sphere N RADIUS: the cube [-1,1]^3 cut into N x N quads per side, pushed onto a sphere (RADIUS 0: the cube).
cube_sphere() {
  awk -v n="$1" -v R="$2" 'function id(x, y, z,   key, l) {
      key = x "," y "," z
      if (!(key in index_of)) {
        px = 2*x/n - 1; py = 2*y/n - 1; pz = 2*z/n - 1; l = sqrt(px*px + py*py + pz*pz)
        if (R > 0) { px *= R/l; py *= R/l; pz *= R/l }
        printf "v %.17g %.17g %.17g\n", px, py, pz
        index_of[key] = ++count
      }
      return index_of[key]
    }
    function corner(a, s, u, v,   c) { c[a] = s*n; c[(a+1)%3] = u; c[(a+2)%3] = v; return id(c[0], c[1], c[2]) }
    BEGIN {
      for (a = 0; a < 3; a++) for (s = 0; s <= 1; s++) for (u = 0; u < n; u++) for (v = 0; v < n; v++) {
        q0 = corner(a, s, u, v); q1 = corner(a, s, u+1, v); q2 = corner(a, s, u+1, v+1); q3 = corner(a, s, u, v+1)
        faces[++nf] = s ? q0 " " q1 " " q2 " " q3 : q3 " " q2 " " q1 " " q0
      }
      for (f = 1; f <= nf; f++) print "f " faces[f]
    }'
}

# field FILE KEY: the first number after "KEY": in a JSON report; FILE - reads stdin.
field() { grep -o "\"$2\":[^,}]*" "$1" | head -1 | cut -d: -f2; }
# group FILE NAME: the text of the JSON object "NAME" (the groups hold no nested objects).
group() { grep -o "\"$2\":{[^}]*}" "$1"; }
# check AWK-CONDITION MESSAGE: fails unless the condition on the numbers holds.
check() { awk "BEGIN { exit !($1) }" || fail "$2"; }

quad_torus 32 16 > torus.quad.obj
ssq-generate torus --major 64 --minor 32 -o torus.obj
cube_sphere 1 0 > cube.obj
cube_sphere 16 1.01 > sphere101.quad.obj
ssq-generate sphere --subdivisions 5 -o sphere.obj

# A regular quad torus: all valence 4, right angles on average, χ = 0 kept, valid.
ssq-quality torus.obj torus.quad.obj --require-valid > torus.txt
grep -q '^verdict      valid$' torus.txt || fail "quad torus not valid: $(cat torus.txt)"
grep -q '^valence      4:512$' torus.txt || fail "quad torus valences: $(grep valence torus.txt)"
grep -q '(0 extraordinary' torus.txt || fail "quad torus has extraordinary vertices"
grep -q 'chi 0 (input 0)' torus.txt || fail "χ not 0 vs 0"
ssq-quality torus.obj torus.quad.obj --json -o torus.json
grep -q '"format":"ssq-quality"' torus.json || fail "no format in the JSON report"
mean_angle=$(group torus.json angles | field - mean)
check "$mean_angle > 89.5 && $mean_angle < 90.5" "torus mean angle $mean_angle"
check "$(group torus.json valence | field - extraordinary) == 0 && $(group torus.json valence | field - max) == 4" \
  "torus valences in JSON: $(group torus.json valence)"
check "$(field torus.json hausdorff_relative) < 0.01" "torus Hausdorff $(field torus.json hausdorff_relative)"

# Same bytes on every run and with any number of threads.
ssq-quality torus.obj torus.quad.obj --json --threads 1 > torus.1.json
ssq-quality torus.obj torus.quad.obj --json --threads 2 > torus.2.json
cmp -s torus.json torus.1.json || fail "JSON report differs between runs"
cmp -s torus.1.json torus.2.json || fail "JSON report depends on --threads"

# A mesh against itself is at distance 0.
ssq-quality sphere.obj sphere.obj --json > self.json
check "$(field self.json hausdorff_relative) < 1e-12" "self Hausdorff $(field self.json hausdorff_relative)"
grep -q '"all_quads":false' self.json || fail "a triangle mesh passed as all quads"

# Radius 1.01 against radius 1: Hausdorff 0.01 (up to the chords' sagitta), relative to the diagonal.
ssq-quality sphere.obj sphere101.quad.obj --json > offset.json
diagonal=$(field offset.json bbox_diagonal)
check "$(field offset.json hausdorff) > 0.00999 && $(field offset.json hausdorff) < 0.0105" "offset Hausdorff $(field offset.json hausdorff)"
check "$(field offset.json hausdorff_relative) * $diagonal - $(field offset.json hausdorff) < 1e-12" "relative Hausdorff is not over the diagonal"
grep -q '"valid":true' offset.json || fail "offset cube sphere not valid"

# Cube: 8 extraordinary valence-3 vertices.
ssq-quality cube.obj cube.obj > cube.txt
grep -q '^vertices     8 (8 extraordinary' cube.txt || fail "cube extraordinary count: $(grep vertices cube.txt)"

# Quad file on standard input: the same report but for the name.
ssq-quality cube.obj - < cube.obj > cube.stdin.txt
diff <(tail -n +2 cube.txt) <(tail -n +2 cube.stdin.txt) >/dev/null || fail "stdin report differs"
head -1 cube.stdin.txt | grep -q '<stdin>' || fail "stdin not named"

# One flipped face; a hole: reported, exit 0, but --require-valid fails with nothing on stdout.
cube_sphere 8 1 > ball.obj
awk '/^f/ && ++n == 40 {print "f", $5, $4, $3, $2; next} {print}' ball.obj > flipped.quad.obj
ssq-quality sphere.obj flipped.quad.obj > flipped.txt
grep -q '^flips        1 flipped faces, 4 inverted corners$' flipped.txt || fail "flip not found: $(grep flips flipped.txt)"
expect_status 1 ssq-quality sphere.obj flipped.quad.obj --require-valid
awk '/^f/ && ++n == 40 {next} {print}' ball.obj > holed.quad.obj
ssq-quality sphere.obj holed.quad.obj > holed.txt
grep -q '^topology     4 boundary edges in 1 loops' holed.txt || fail "hole not found: $(grep topology holed.txt)"
grep -q '^verdict      not valid: 4 boundary edges; topology changed' holed.txt || fail "hole verdict: $(tail -1 holed.txt)"
expect_status 1 ssq-quality sphere.obj holed.quad.obj --require-valid -o out.txt
grep -q 'error: holed.quad.obj: not a valid quad remesh of sphere.obj: 4 boundary edges' "$WORK/stderr" || fail "require-valid message: $(cat "$WORK/stderr")"
[ ! -e out.txt ] || fail "--require-valid failure left a report"

# -o writes the report and nothing goes to stdout.
ssq-quality cube.obj cube.obj -o report.txt > stdout.txt
[ -s report.txt ] && [ ! -s stdout.txt ] || fail "-o did not write the report alone"

# Refused inputs: malformed quad file, missing file, both on stdin.
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3 7\n' > range.quad.obj
expect_status 65 ssq-quality cube.obj range.quad.obj
grep -q 'range.quad.obj: face 0 refers to vertex 6' "$WORK/stderr" || fail "range message: $(cat "$WORK/stderr")"
expect_status 74 ssq-quality cube.obj missing.obj
expect_status 2 ssq-quality - - < cube.obj
no_leftovers
echo "quality: ok"
