#!/usr/bin/env bash
# Signals leave no output behind; the same inputs give the same bytes.
source "$(dirname "$0")/lib.sh"

# SIGINT and SIGTERM in the middle of a long solve: the tool dies by the
# signal and no output (or temporary) file remains.
ssq-generate sphere --subdivisions 6 -o big.obj
ssq-laplace big.obj -o L.mtx --mass M.mtx
for signal in INT TERM; do
  ssq-eigs L.mtx --mass M.mtx -k 150 -o E.json 2>/dev/null &
  pid=$!
  sleep 1
  kill -s "$signal" "$pid"
  status=0
  wait "$pid" || status=$?
  [ "$status" -gt 128 ] || fail "ssq-eigs killed by SIG$signal exited $status"
  [ ! -e E.json ] || fail "output left after SIG$signal"
  no_leftovers
done

# The driver killed in the middle of a stage takes that stage with it and
# leaves no output. expect_killed PID FOLDER OUTPUT: SIGTERM to driver PID,
# which must die by it, leaving no stage of its work FOLDER running and no OUTPUT.
expect_killed() {
  kill -s TERM "$1"
  local status=0
  wait "$1" || status=$?
  [ "$status" -gt 128 ] || fail "ssq-quadrangulate killed by SIGTERM exited $status"
  # The stage got the signal before the driver died; give it up to 5 s to go.
  for _ in $(seq 100); do pgrep -f "$2" >/dev/null || break; sleep 0.05; done
  ! pgrep -f "$2" >/dev/null || fail "a stage of the killed driver is still running: $(pgrep -af "$2")"
  [ ! -e "$3" ] || fail "output left by the killed driver"
  no_leftovers
}
ssq-quadrangulate big.obj -o big.quads.obj --keep "$WORK/killed" -q 2>/dev/null &
pid=$!
sleep 2
expect_killed "$pid" "$WORK/killed" big.quads.obj
# The same while two candidates relax at once (--threads 2): both go.
make_ellipsoid e4.obj
ssq-quadrangulate e4.obj -o e4.quads.obj --keep "$WORK/killed2" --threads 2 -q 2>/dev/null &
pid=$!
# Killed as soon as a stage on a candidate's parameterization is seen (asking
# again could miss it: the ellipsoid's relaxations take a fraction of a second).
reached=no
for _ in $(seq 1200); do pgrep -f "$WORK/killed2/param\." >/dev/null && reached=yes && break; sleep 0.05; done
[ "$reached" = yes ] || fail "the driver on e4.obj never reached the relaxation"
expect_killed "$pid" "$WORK/killed2" e4.quads.obj

# Determinism: byte-identical outputs run after run (same file names, since
# documents record their inputs' names, in two folders).
ssq-generate genus --genus 2 --resolution 4 -o g2.obj
for run in 1 2; do
  mkdir -p run$run
  (cd run$run &&
    ssq-laplace ../g2.obj -o L.mtx --mass M.mtx -q &&
    ssq-eigs L.mtx --mass M.mtx -k 30 -o E.json -q &&
    ssq-msc ../g2.obj E.json --vector 20 -o C.json -q &&
    ssq-dual ../g2.obj C.json -o D.json -q)
done
for run in 1 2; do
  (cd run$run &&
    ssq-relax ../g2.obj D.json --best-effort -o P.json -q 2>/dev/null &&
    ssq-remesh ../g2.obj P.json -d 6 -o Q.obj -q &&
    ssq-quality ../g2.obj Q.obj --json --threads "$run" -o R.json -q)
done
for f in L.mtx M.mtx E.json C.json D.json P.json Q.obj R.json; do cmp -s run1/$f run2/$f || fail "$f differs between runs"; done
cp run1/E.json E1.json
# The band table and the selection do not depend on the thread count.
ssq-select g2.obj E1.json --vectors 10,15,20,25 --threads 1 -o S1.json --winner W1.json -q
ssq-select g2.obj E1.json --vectors 10,15,20,25 --threads 2 -o S2.json --winner W2.json -q
cmp -s S1.json S2.json || fail "ssq-select ranking depends on the thread count"
cmp -s W1.json W2.json || fail "ssq-select winner depends on the thread count"
# The whole pipeline through the driver, with 1 and 2 threads: the same quad
# mesh, parameterization, ranking and quality report (the documents differ
# only in the names of the work folders and outputs they record).
ssq-generate sphere --subdivisions 4 -o sphere.obj
for threads in 1 2; do
  ssq-quadrangulate sphere.obj -o "quads$threads.obj" --keep "work$threads" --threads "$threads" -q ||
    fail "ssq-quadrangulate on the sphere with $threads threads failed"
done
cmp -s quads1.obj quads2.obj || fail "ssq-quadrangulate output depends on the thread count"
for doc in param select quality; do
  for threads in 1 2; do sed "s#/work$threads/#/work/#g; s#quads$threads.obj#quads.obj#g" "work$threads/$doc.json" >"$doc$threads.json"; done
  cmp -s "${doc}1.json" "${doc}2.json" || fail "work/$doc.json depends on the thread count"
done
jq -e '.valid' work1/quality.json >/dev/null || fail "the driver's sphere remesh is not valid"
[ -x work1/commands.sh ] || fail "no commands.sh in the kept work folder"
echo "reliability: ok"
