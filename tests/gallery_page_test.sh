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
page=../../docs/gallery/index.html
want=$(grep -o '<img ' "$root/docs/gallery/index.html" | wc -l)
r=$(check "$page")
echo "index.html ($want <img> tags): $r"
if ! echo "$r" | grep -q "images=$want broken=0 errors=0"; then
  echo "FAIL: the gallery page has broken images or script errors"
  fail=1
fi
[ "$want" -ge 6 ] || { echo "FAIL: only $want images on the page"; fail=1; }
# The page of haze's own plugin test scenes (bench/plugins.sh), the same way.
page=../../docs/plugins/index.html
want=$(grep -o '<img ' "$root/docs/plugins/index.html" | wc -l)
r=$(check "$page")
echo "plugins/index.html ($want <img> tags): $r"
if ! echo "$r" | grep -q "images=$want broken=0 errors=0"; then
  echo "FAIL: the plugin page has broken images or script errors"
  fail=1
fi
[ "$want" -ge 6 ] || { echo "FAIL: only $want images on the plugin page"; fail=1; }
exit $fail
