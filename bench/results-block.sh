#!/usr/bin/env bash
# bench/results-block.sh BEGIN END BLOCKFILE [TITLE]: replaces the lines from BEGIN to END
# (the marker lines, inclusive) of docs/results.md by BLOCKFILE (which carries the
# markers itself); the first time, TITLE and the markers are added at the end. Used by
# bench/gallery.sh and bench/plugins.sh.
set -euo pipefail
begin=$1 end=$2 block=$3 title=${4:-}
if ! grep -q "$begin" docs/results.md; then
  printf '\n%s\n\n%s\n%s\n' "$title" "$begin" "$end" >> docs/results.md
fi
awk -v b="$begin" -v e="$end" -v f="$block" '
  $0 == b { while ((getline l < f) > 0) print l; skip = 1; next }
  $0 == e { skip = 0; next }
  !skip { print }' docs/results.md > out/results.md.new
mv out/results.md.new docs/results.md
