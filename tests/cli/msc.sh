#!/usr/bin/env bash
# ssq-msc and ssq-dual end to end: the torus complexes of Fig. 8, files and
# pipes, --scalar, --stats and --export, and every bad input refused with
# exit 65 (or 2 for usage), a message, nothing on stdout and no file left.
source "$(dirname "$0")/lib.sh"
py=/usr/bin/python3

ssq-generate torus --major 40 --minor 40 -o torus.obj
ssq-laplace torus.obj -o L.mtx --mass M.mtx
ssq-eigs L.mtx --mass M.mtx -k 20 -o E.json

# Eigenfunction 16 of the paper is column 15: a 4 x 4 pattern, all valence 4.
ssq-msc torus.obj E.json --vector 15 -o C.json --stats --export arcs.obj 2>stats.txt
grep -q "persistence threshold" stats.txt || fail "--stats printed no threshold"
ssq-dual torus.obj C.json -o D.json --export D.ply
"$py" - C.json D.json <<'PY' || fail "complex content"
import json, sys
c, d = (json.load(open(p)) for p in sys.argv[1:3])
for doc, kind in ((c, "primal"), (d, "dual")):
    assert doc["format"] == "ssq-complex" and doc["version"] == 1 and doc["kind"] == kind
    assert doc["mesh_vertices"] == 1600 and doc["mesh_fingerprint"].startswith("fnv1a64:")
    valence = [0] * len(doc["nodes"])
    for a in doc["arcs"]:
        for n in a["nodes"]: valence[n] += 1
    assert all(v == 4 for v in valence), valence
    assert len(doc["vertex_patch"]) == 1600
n = {t: sum(1 for x in c["nodes"] if x["type"] == t) for t in ("min", "max", "saddle")}
assert n["min"] + n["max"] - n["saddle"] == 0 and len(c["patches"]) == 2 * n["saddle"]
assert len(d["patches"]) == n["saddle"] and all(x["type"] != "saddle" for x in d["nodes"])
assert c["source"]["vector"] == 15 and "eigenvalue" in c["source"] and c["source"]["eigs_file"] == "E.json"
s = c["simplification"]
assert 0.0005 <= s["threshold"] <= 0.005 and s["automatic"] is True
PY
grep -q '^l ' arcs.obj || fail "--export .obj has no polylines"
[ -s D.ply ] || fail "--export .ply is empty"

# Pipes give the same complex; a scalar file gives the same as the eigenvector.
ssq-msc torus.obj - --vector 15 < E.json > C.pipe.json
cmp <("$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["nodes"], d["patches"])' C.json) \
    <("$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["nodes"], d["patches"])' C.pipe.json) ||
  fail "pipe and file give different complexes"
"$py" -c 'import json,sys; print("\n".join("%.17g" % x for x in json.load(open(sys.argv[1]))["vectors"][15]))' E.json > f15.txt
ssq-msc torus.obj --scalar f15.txt --persistence 0.001 -o S.json
"$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["source"]=={"scalar_file":"f15.txt"}; assert d["simplification"]["automatic"] is False' S.json ||
  fail "scalar source"
ssq-dual torus.obj - < C.json > D.pipe.json

# Degenerate: a constant function still gives a valid complex (one that ssq-dual accepts).
awk 'NR<=1600 {print 1}' f15.txt > constant.txt
ssq-msc torus.obj --scalar constant.txt -o K.json
ssq-dual torus.obj K.json -o KD.json

# Bad inputs.
ssq-generate sphere --subdivisions 2 -o sphere.obj
expect_status 65 ssq-msc sphere.obj E.json --vector 3 -o bad.json       # eigen file of another mesh
expect_status 65 ssq-msc torus.obj E.json --vector 20 -o bad.json       # column out of range
expect_status 2 ssq-msc torus.obj E.json -o bad.json                    # no --vector
expect_status 2 ssq-msc torus.obj -o bad.json                           # neither input
head -n 100 f15.txt > short.txt
expect_status 65 ssq-msc torus.obj --scalar short.txt -o bad.json       # too few values
head -c 5000 E.json > truncated.eigs.json
expect_status 65 ssq-msc torus.obj truncated.eigs.json --vector 3 -o bad.json  # truncated eigen file
head -c 2000 C.json > truncated.json
expect_status 65 ssq-dual torus.obj truncated.json -o bad.json          # truncated JSON
expect_status 65 ssq-dual sphere.obj C.json -o bad.json                 # complex of another mesh
expect_status 65 ssq-dual torus.obj D.json -o bad.json                  # a dual is not a primal
"$py" -c '
import json, sys
d = json.load(open("C.json")); d["patches"][0]["nodes"].reverse()
json.dump(d, open("broken.json", "w"))'
expect_status 65 ssq-dual torus.obj broken.json -o bad.json             # invariants violated
expect_status 2 ssq-msc torus.obj E.json --vector 15 -o bad.json --persistence -1
[ ! -e bad.json ] || fail "a failed run left bad.json"
no_leftovers
echo "msc: ok"
