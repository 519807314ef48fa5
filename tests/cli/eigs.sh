#!/usr/bin/env bash
# ssq-eigs as a Unix filter: pipes, files, both encodings, --export-ply, and
# every bad input refused with its code, nothing on stdout and no file left.
source "$(dirname "$0")/lib.sh"

py=/usr/bin/python3
eigenvalues() {  # FILE (JSON eigen file) → one eigenvalue per line, 17 digits
  "$py" -c 'import json,sys; print("\n".join("%.17g" % x for x in json.load(open(sys.argv[1]))["eigenvalues"]))' "$1"
}

ssq-generate sphere --subdivisions 3 -o sphere.obj  # 642 vertices
ssq-laplace sphere.obj -o L.mtx --mass M.mtx

# Files and pipes give the same eigen file.
ssq-eigs L.mtx --mass M.mtx -k 9 -o E.json
ssq-laplace - < sphere.obj | ssq-eigs - --mass M.mtx -k 9 > E.pipe.json
diff <(eigenvalues E.json) <(eigenvalues E.pipe.json) >/dev/null || fail "pipe and files give different eigenvalues"

# The sphere: 0, then 2 three times, then 6 five times (within 1%).
eigenvalues E.json | awk 'NR==1 && ($1 > 1e-8 || $1 < -1e-8) {exit 1}
  NR>=2 && NR<=4 && ($1 < 1.98 || $1 > 2.02) {exit 1} NR>=5 && ($1 < 5.94 || $1 > 6.06) {exit 1}' ||
  fail "sphere spectrum is not 0, 2 (x3), 6 (x5): $(eigenvalues E.json | tr '\n' ' ')"
"$py" - E.json <<'EOF' || fail "eigen file content"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "ssq-eigs" and d["version"] == 1 and d["problem"] == "generalized" and d["which"] == "smallest"
assert d["n"] == 642 and d["k"] == 9 and len(d["vectors"]) == 9 and all(len(v) == 642 for v in d["vectors"])
assert len(d["eigengaps"]) == 8 and max(d["residuals"]) < 1e-8
assert d["mesh_fingerprint"].startswith("fnv1a64:") and d["laplacian"]["stiffness"]["metadata"]["kind"] == "stiffness"
assert d["sigma"] < 0
EOF

# Binary encoding: same numbers, read back transparently (by ssq-eigs --export-ply and ssq-render).
ssq-eigs L.mtx --mass M.mtx -k 9 -o E.bin
ssq-eigs L.mtx --mass M.mtx -k 9 --binary > E.stdout.bin
cmp -s E.bin E.stdout.bin || fail "--binary on stdout differs from -o E.bin"
head -1 E.bin | "$py" -c 'import json,sys; d=json.loads(sys.stdin.readline()); assert d["vectors"]["columns"] == 9' ||
  fail "binary header is not a JSON line"
"$py" - E.json E.bin <<'EOF' || fail "binary and JSON files disagree"
import json, struct, sys
j = json.load(open(sys.argv[1]))
raw = open(sys.argv[2], "rb").read()
cut = raw.index(b"\n")
h = json.loads(raw[:cut])
assert h["eigenvalues"] == j["eigenvalues"]
n, k = h["n"], h["k"]
values = struct.unpack("<%dd" % (n * k), raw[cut + 1:])
assert [list(values[i * n:(i + 1) * n]) for i in range(k)] == j["vectors"]
EOF

# Standard problem and nearest sigma.
ssq-eigs L.mtx -k 4 -o S.json
"$py" -c 'import json; d=json.load(open("S.json")); assert d["problem"] == "standard" and d["laplacian"]["mass"] is None'
ssq-eigs L.mtx --mass M.mtx -k 5 --sigma 6.1 -o N.json
"$py" -c 'import json; d=json.load(open("N.json")); assert d["which"] == "nearest" and d["sigma"] == 6.1
assert all(5.9 < x < 6.1 for x in d["eigenvalues"]) and d["solver"]["eigenvalues_below_sigma"] == 9' ||
  fail "the 5 eigenvalues nearest 6.1 are not the l = 2 multiplet, above 9 others"
ssq-eigs L.mtx --mass M.mtx -k 3 --table | grep -q '^1 1.99' || fail "--table"

# --export-ply: eigenvector as vertex quality and colour on the same mesh.
ssq-generate torus --major 12 --minor 8 -o torus.obj
ssq-eigs L.mtx --mass M.mtx -k 4 --export-ply 3 v3.ply --mesh sphere.obj -o E4.json
head -c 400 v3.ply | grep -q "property float quality\|property double quality\|quality" || fail "no quality in PLY"
head -c 400 v3.ply | grep -q "element vertex 642" || fail "PLY vertex count"
# ... also from an existing eigen file, either encoding, without solving again.
ssq-eigs E.bin --export-ply 3 v3.bin.ply --mesh sphere.obj
ssq-eigs E.json --export-ply 3 v3.json.ply --mesh sphere.obj
cmp -s v3.bin.ply v3.json.ply || fail "--export-ply from JSON and binary eigen files differ"
expect_status 2 ssq-eigs E.json -k 3 -o out.json
expect_status 65 ssq-eigs E.json --export-ply 9 out.ply --mesh sphere.obj
expect_status 65 ssq-eigs E.json --export-ply 0 out.ply --mesh torus.obj

# Bad inputs: documented status, nothing on stdout, no file left behind.
ssq-generate torus --major 12 --minor 8 -o torus.obj
ssq-laplace torus.obj -o Lt.mtx --mass Mt.mtx
head -c 2000 L.mtx > truncated.mtx
printf 'this is not a matrix\n' > garbage.mtx
printf '%%%%MatrixMarket matrix coordinate real general\n3 2 2\n1 1 1\n2 2 1\n' > rect.mtx
printf '%%%%MatrixMarket matrix coordinate real general\n3 3 4\n1 1 2\n2 2 2\n3 3 2\n1 2 -1\n' > asym.mtx
printf '%%%%MatrixMarket matrix coordinate real general\n%%ssq kind=mass\n3 3 3\n1 1 2\n2 2 2\n3 3 2\n' > mass-as-l.mtx
expect_status 65 ssq-eigs truncated.mtx --mass M.mtx -k 4 -o out.json
expect_status 65 ssq-eigs garbage.mtx -k 4 -o out.json
expect_status 65 ssq-eigs rect.mtx -k 1 -o out.json
expect_status 65 ssq-eigs asym.mtx -k 1 -o out.json
expect_status 65 ssq-eigs mass-as-l.mtx -k 1 -o out.json
expect_status 65 ssq-eigs L.mtx --mass Mt.mtx -k 4 -o out.json        # mass of the wrong size
expect_status 65 ssq-eigs L.mtx --mass L.mtx -k 4 -o out.json         # stiffness given as mass
expect_status 65 ssq-eigs L.mtx -k 642 -o out.json                    # k ≥ n
expect_status 65 ssq-eigs L.mtx --mass M.mtx -k 2 --export-ply 0 out.ply --mesh torus.obj -o out.json
expect_status 74 ssq-eigs missing.mtx -k 2 -o out.json
expect_status 2 ssq-eigs L.mtx -o out.json                            # no -k
expect_status 2 ssq-eigs L.mtx -k 0 -o out.json
expect_status 2 ssq-eigs L.mtx -k 4 --ncv 3 -o out.json
expect_status 2 ssq-eigs L.mtx -k 4 --export-ply 0 out.ply -o out.json   # no --mesh
expect_status 2 ssq-eigs L.mtx -k 4 --export-ply 4 out.ply --mesh sphere.obj -o out.json
expect_status 2 ssq-eigs - --mass - -k 4 -o out.json < L.mtx
expect_status 1 ssq-eigs L.mtx --mass M.mtx -k 20 --ncv 21 --max-iterations 1 --tolerance 0 -o out.json
# Mixing the Laplacians of two meshes of the same size is caught by the fingerprints.
ssq-generate torus --major 12 --minor 8 --minor-radius 0.3 -o torus2.obj
ssq-laplace torus2.obj -o Lt2.mtx --mass Mt2.mtx
expect_status 65 ssq-eigs Lt.mtx --mass Mt2.mtx -k 2 -o out.json
ls out.* >/dev/null 2>&1 && fail "a failed run left an output file: $(ls out.*)"
no_leftovers
echo "eigs: ok"
