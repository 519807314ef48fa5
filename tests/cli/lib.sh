# Helpers for the end-to-end tests; sourced by tests/cli/*.sh.
# Environment: SSQ_BIN (built tools), SSQ_SOURCE (source tree), SSQ_SHARED (../shared, may be absent).
set -euo pipefail
export PATH="$SSQ_BIN:$PATH"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/ssq-test.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_status CODE cmd... : runs cmd, asserts its exit status and that it wrote nothing to stdout.
expect_status() {
  local expected=$1; shift
  local status=0
  "$@" >"$WORK/stdout" 2>"$WORK/stderr" || status=$?
  [ "$status" -eq "$expected" ] || fail "'$*' exited $status, expected $expected; stderr: $(cat "$WORK/stderr")"
  [ ! -s "$WORK/stdout" ] || fail "'$*' wrote to stdout on failure"
  if [ "$expected" -ne 0 ]; then
    [ "$(wc -l <"$WORK/stderr")" -ge 1 ] || fail "'$*' failed silently"
  fi
}

# no_leftovers DIR : asserts no temporary output files remain.
no_leftovers() {
  local left
  left=$(find "${1:-$WORK}" -name '*.tmp.*' | head -1)
  [ -z "$left" ] || fail "temporary file left behind: $left"
}

# need_shared : skip (exit 77) when ../shared/meshes is absent.
need_shared() {
  [ -d "${SSQ_SHARED:-}/meshes" ] || { echo "skipped: no shared meshes"; exit 77; }
}

# make_ellipsoid FILE : an icosphere (2562 vertices) scaled to axes 1, 0.9, 0.8,
# so that no Laplacian eigenvalue is repeated.
make_ellipsoid() {
  ssq-generate -q sphere --subdivisions 4 -o "$WORK/round.obj"
  awk '/^v / { printf "v %.17g %.17g %.17g\n", $2, 0.9 * $3, 0.8 * $4; next } { print }' "$WORK/round.obj" >"$1"
}
