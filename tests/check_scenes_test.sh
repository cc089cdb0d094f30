#!/usr/bin/env bash
# tools/check-scenes.sh on a folder of three scenes: one that loads only with the
# parameter its --defines file gives, one with a plugin haze lacks, and a fragment that
# another includes. Checks the rows, the skipped fragment and the --compare columns.
# Usage: check_scenes_test.sh HAZE_BINARY
set -u
haze=$1
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { printf 'check_scenes_test: %s\n' "$1" >&2; printf '%s\n' "$out" >&2; exit 1; }

mkdir -p "$tmp/corpus/sub"
cp "$root/tests/data/materials.xml" "$tmp/corpus/sub/"
# fog_spot.xml without its <default>: $density must come from the defines file.
grep -v '<default name="density"' "$root/tests/data/fog_spot.xml" > "$tmp/corpus/sub/fog.xml"
printf '<scene version="0.6.0"><shape type="nope"/></scene>\n' > "$tmp/corpus/bad.xml"
printf '# scene parameters\nsub/fog.xml density=0.2  # thin fog\n' > "$tmp/defines"

out=$(HAZE=$haze bash "$root/tools/check-scenes.sh" --size 8x8 --time 1 "$tmp/corpus" 2>&1) \
  || fail "exit status $? without --defines"
grep -q '^sub/fog.xml .* no .*undefined parameter \$density' <<< "$out" \
  || fail "the scene without its parameter should not load"
out=$(HAZE=$haze bash "$root/tools/check-scenes.sh" --size 8x8 --time 1 --defines "$tmp/defines" \
  --compare 0.3 --reference 1 --markdown "$tmp/corpus" 2>&1) || fail "exit status $?"
grep -q '^| bad.xml | 0.6.0 | no | 0 | - | `shape/nope` | [0-9.]* | - | - |$' <<< "$out" \
  || fail "bad.xml's row"
grep -qE '^\| sub/fog.xml \| 0.6.0 \| yes \| 0 \| yes \| - \| [0-9.]+ \| [0-9.e-]+ \| [0-9.e-]+ \|$' \
  <<< "$out" || fail "sub/fog.xml's row (loads with the define, both relMSEs)"
grep -q 'materials.xml' <<< "$out" && fail "the included fragment was checked as a scene"
grep -q '^2 scenes, 1 load, 1 render$' <<< "$out" || fail "the counts"
# Bad usage exits 1 with one line.
for bad in "--size 8" "--compare 0" "--reference 3" "--defines $tmp/none"; do
  # shellcheck disable=SC2086  # the options split on purpose
  out=$(HAZE=$haze bash "$root/tools/check-scenes.sh" $bad "$tmp/corpus" 2>&1)
  [ $? -eq 1 ] || fail "'$bad' should exit 1"
done
echo "check_scenes_test: ok"
