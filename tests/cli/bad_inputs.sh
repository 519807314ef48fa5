#!/usr/bin/env bash
# Runs every row of tests/bad-inputs.tsv: each bad input must fail with its
# documented exit status, one message on stderr, nothing on stdout and no file left.
source "$(dirname "$0")/lib.sh"
source "$SSQ_SOURCE/tests/bad-inputs-fixtures.sh"
make_bad_input_fixtures

rows=0
while IFS=$'\t' read -r expected description command; do
  [[ -z "$expected" || "$expected" == \#* ]] && continue
  rows=$((rows + 1))
  rm -f out.*
  status=0
  bash -c "$command" >stdout 2>stderr || status=$?
  [ "$status" -eq "$expected" ] || fail "$description: exit $status, expected $expected ($command); stderr: $(head -c 300 stderr)"
  [ ! -s stdout ] || fail "$description: wrote to stdout"
  [ "$(grep -c . stderr)" -ge 1 ] || fail "$description: no message on stderr"
  grep -q "error: " stderr || fail "$description: message lacks 'error: ' ($(head -c 200 stderr))"
  ls out.* >/dev/null 2>&1 && fail "$description: left an output file"
  no_leftovers "$WORK"
done < "$SSQ_SOURCE/tests/bad-inputs.tsv"
echo "bad inputs: $rows rows passed"
