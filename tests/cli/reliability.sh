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

# Determinism: byte-identical outputs run after run.
ssq-generate genus --genus 2 --resolution 4 -o g2.obj
for run in 1 2; do
  ssq-laplace g2.obj -o L$run.mtx --mass M$run.mtx -q
  ssq-eigs L$run.mtx --mass M$run.mtx -k 30 -o E$run.json -q
  ssq-msc g2.obj E$run.json --vector 20 -o C$run.json -q
  ssq-dual g2.obj C$run.json -o D$run.json -q
done
for f in L M; do cmp -s ${f}1.mtx ${f}2.mtx || fail "$f.mtx differs between runs"; done
for f in E C D; do cmp -s ${f}1.json ${f}2.json || fail "$f.json differs between runs"; done
# The band table and the selection do not depend on the thread count.
ssq-select g2.obj E1.json --vectors 10,15,20,25 --threads 1 -o S1.json --winner W1.json -q
ssq-select g2.obj E1.json --vectors 10,15,20,25 --threads 2 -o S2.json --winner W2.json -q
cmp -s S1.json S2.json || fail "ssq-select ranking depends on the thread count"
cmp -s W1.json W2.json || fail "ssq-select winner depends on the thread count"
echo "reliability: ok"
