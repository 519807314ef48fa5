#!/usr/bin/env bash
# ssq-select's preference for a direction (Fig. 13) end to end: --align X,Y,Z
# and --align-field FILE (a direction per vertex) rank alike for the same
# direction, a line field's signs do not matter, bad fields are refused with
# exit 65 (usage errors 2) and nothing written; the driver hands --align on
# and takes the first good candidate of the ranking (align_choice.py; more
# of the driver's --align in quadrangulate.sh, left out of the sanitizer run).
source "$(dirname "$0")/lib.sh"
py=/usr/bin/python3

make_ellipsoid ellipsoid.obj
ssq-laplace -q ellipsoid.obj -o L.mtx --mass M.mtx
ssq-eigs -q L.mtx --mass M.mtx -k 16 -o E.json
vectors=4,5,6,7,8,9,10,11,12,13,14,15

ssq-select -q ellipsoid.obj E.json --vectors $vectors --align 1,0,0 -o constant.json
vertices=$(grep -c '^v ' ellipsoid.obj)
awk -v n="$vertices" 'BEGIN { print "# the x axis at every vertex"; for (i = 0; i < n; ++i) print "1 0 0" }' >x.txt
awk -v n="$vertices" 'BEGIN { for (i = 0; i < n; ++i) print (i % 2 ? "-2 0 0" : "0.5 0 0") }' >x-signed.txt
ssq-select -q ellipsoid.obj E.json --vectors $vectors --align-field x.txt -o field.json
ssq-select -q ellipsoid.obj E.json --vectors $vectors --align-field x-signed.txt -o signed.json
ssq-select -q ellipsoid.obj E.json --vectors $vectors -o plain.json
"$py" - constant.json field.json signed.json plain.json <<'PY' || fail "alignment rankings"
import json, sys
constant, field, signed, plain = (json.load(open(p)) for p in sys.argv[1:5])
key = lambda doc: [(c["vector"], c["kind"]) for c in doc["ranking"]]
for doc in (field, signed):
    assert key(doc) == key(constant), (key(doc), key(constant))
    for a, b in zip(doc["ranking"], constant["ranking"]):
        assert abs(a["alignment"] - b["alignment"]) < 1e-9, (a, b)
assert field["generator"]["parameters"]["align_field"] == "x.txt"
assert all(c["alignment"] == 0 for c in plain["ranking"])
assert all(0 < c["alignment"] <= 1 for c in constant["ranking"] if c["relaxed"])
# The winner follows x at least as well as the least distorted complex does.
best = min((c for c in constant["ranking"] if c["relaxed"]), key=lambda c: c["distortion"])
assert constant["winner"]["alignment"] >= best["alignment"] - 1e-12, (constant["winner"], best)
PY

# Bad fields: the file named, exit 65, no ranking written; usage errors 2.
head -n 100 x.txt >short.txt
expect_status 65 ssq-select -q ellipsoid.obj E.json --align-field short.txt -o out.json
grep -q "short.txt: 99 directions, but the mesh has $vertices vertices" "$WORK/stderr" || fail "short field: $(cat "$WORK/stderr")"
{ cat x.txt; echo "1 0"; } >ragged.txt
expect_status 65 ssq-select -q ellipsoid.obj E.json --align-field ragged.txt -o out.json
grep -q "ragged.txt" "$WORK/stderr" || fail "ragged field: $(cat "$WORK/stderr")"
sed '5s/.*/1 nan 0/' x.txt >nan.txt
expect_status 65 ssq-select -q ellipsoid.obj E.json --align-field nan.txt -o out.json
grep -q "nan.txt" "$WORK/stderr" || fail "non-finite field: $(cat "$WORK/stderr")"
expect_status 2 ssq-select -q ellipsoid.obj E.json --align 1,0,0 --align-field x.txt -o out.json
expect_status 2 ssq-select -q ellipsoid.obj E.json --align 0,0,0 -o out.json
[ ! -e out.json ] || fail "a refused selection wrote its output"
no_leftovers

# The driver gives --align to ssq-select (commands.sh says so) and the
# winner's alignment is measured; a zero direction is a usage error.
ssq-quadrangulate -q ellipsoid.obj -o quads.obj --align 1,0,0 --keep W
grep -q 'ssq-select .*--align 1,0,0' W/commands.sh || fail "the driver did not pass --align on"
"$py" - W/pipeline.json W/select.json <<'PY' || fail "driver alignment"
import json, sys
pipeline, select = (json.load(open(p)) for p in sys.argv[1:3])
assert pipeline["winner"]["alignment"] > 0, pipeline["winner"]
assert select["generator"]["parameters"]["align"] == [1, 0, 0]
PY
ssq-quality -q ellipsoid.obj quads.obj --require-valid >/dev/null || fail "aligned result not valid"
# Candidates are tried in the ranking's order: the first good enough is taken.
"$py" "$SSQ_SOURCE/tests/cli/align_choice.py" W >/dev/null || fail "the aligned choice along x"
expect_status 2 ssq-quadrangulate -q ellipsoid.obj -o zero.obj --align 0,0,0
[ ! -e zero.obj ] || fail "a refused run wrote its output"
echo "select: ok"
