#!/usr/bin/env bash
# cmake --install puts every tool in PREFIX/bin, its man page in
# PREFIX/share/man/man1 and the schemas in PREFIX/share/ssq/schemas.
source "$(dirname "$0")/lib.sh"
cmake --install "$SSQ_BIN/.." --prefix "$WORK/prefix" >/dev/null
count=0
for tool in "$SSQ_BIN"/ssq-*; do
  [ -x "$tool" ] && [ -f "$tool" ] || continue
  name=$(basename "$tool")
  [ -x "prefix/bin/$name" ] || fail "$name not installed in bin"
  [ -f "prefix/share/man/man1/$name.1" ] || fail "$name.1 not installed"
  "prefix/bin/$name" --version | grep -q "^$name (ssq) " || fail "$name --version"
  count=$((count + 1))
done
[ "$count" -ge 13 ] || fail "only $count tools found"
for schema in "$SSQ_SOURCE"/schemas/*.schema.json; do
  [ -f "prefix/share/ssq/schemas/$(basename "$schema")" ] || fail "$(basename "$schema") not installed"
done
[ -f prefix/share/ssq/remesh.mk ] || fail "remesh.mk not installed"
echo "install: $count tools ok"
