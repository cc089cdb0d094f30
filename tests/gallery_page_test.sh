#!/usr/bin/env bash
# The gallery page (docs/gallery/index.html) and the plugin test scenes' page
# (docs/plugins/index.html) in headless Chromium: every image loads and the pages raise
# no script error. First the same check on tests/page/broken.html, which
# has one missing image and one script error, must report both.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh" --chromium
check() {  # page, relative to tests/page/
  timeout 60 chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files \
    --user-data-dir="$(mktemp -d)" --virtual-time-budget=10000 \
    --dump-dom "file://$root/tests/page/check.html?page=$1" 2>/dev/null |
    sed -n '/<pre id="result">/,/<\/pre>/p'
}
fail=0
r=$(check broken.html)
echo "broken.html: $r"
if ! echo "$r" | grep -q "images=2 broken=1 errors=1"; then
  echo "FAIL: the check did not see broken.html's missing image and script error"
  fail=1
fi
# A page of docs/: every <img> loads, no script error, at least 6 images.
checkDoc() {  # path under docs/, what to call it
  local want r
  want=$(grep -o '<img ' "$root/docs/$1" | wc -l)
  r=$(check "../../docs/$1")
  echo "$1 ($want <img> tags): $r"
  if ! echo "$r" | grep -q "images=$want broken=0 errors=0"; then
    echo "FAIL: $2 has broken images or script errors"
    fail=1
  fi
  [ "$want" -ge 6 ] || { echo "FAIL: only $want images on $2"; fail=1; }
}
checkDoc gallery/index.html "the gallery page"
# The page of haze's own plugin test scenes (bench/plugins.sh).
checkDoc plugins/index.html "the plugin page"
exit $fail
