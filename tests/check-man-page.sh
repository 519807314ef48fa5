#!/usr/bin/env bash
# Usage: check-man-page.sh TOOL PAGE — the page exists, groff parses it without
# warnings, it has the suite's sections, and every long option of --help is documented.
set -euo pipefail
tool=$1 page=$2
[ -f "$page" ] || { echo "missing man page $page"; exit 1; }
warnings=$(groff -man -ww -z "$page" 2>&1 || true)
[ -z "$warnings" ] || { echo "groff warnings in $page:"; echo "$warnings"; exit 1; }
for section in NAME SYNOPSIS DESCRIPTION OPTIONS "EXIT STATUS" EXAMPLES "SEE ALSO"; do
  grep -q "^\.SH \"\?$section\"\?" "$page" || { echo "$page lacks section $section"; exit 1; }
done
status=0
for option in $("$tool" --help | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u); do
  [ "$option" = "--help" ] && continue
  # troff escapes the hyphens: accept \-\-name and --name.
  plain=${option#--}
  grep -qE -- "(\\\\-\\\\-|--)${plain//-/(\\\\-|-)}" "$page" || { echo "$page does not document $option"; status=1; }
done
exit $status
