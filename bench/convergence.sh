#!/usr/bin/env bash
# Convergence of the photon mapper to the reference path tracer as photons grow:
#   bench/convergence.sh [SCENE] [RES] [SPP] [-P extra=... ...]
# Renders a volpath reference once (cached under out/, keyed by the scene's content and
# the resolution), then the photon mapper with 62500 .. 4000000 photons in the global
# and volume maps, and prints photons, seconds, RMSE, relMSE and mean bias from
# `haze diff`. The volume estimate is the march (issue 3's figures) unless an extra
# -P volumeEstimate=... says otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-scenes/smoky-cornell.xml}
res=${2:-64}
spp=${3:-16}
shift $(($# < 3 ? $# : 3))
haze=build/haze
mkdir -p out
key=$(cat "$scene" | sha1sum | cut -c1-12)
ref=out/ref-$(basename "$scene" .xml)-$key-$res.pfm
if [ ! -f "$ref" ]; then
  echo "rendering the volpath reference $ref (4096 spp)..." >&2
  $haze render "$scene" --integrator volpath -D res="$res" --spp 4096 --seed 12345 -o "$ref" -q
fi
printf "| photons per map | seconds | RMSE | relMSE | mean bias |\n|---|---|---|---|---|\n"
for n in 62500 250000 1000000 4000000; do
  img=out/conv-$n.pfm
  stats=out/conv-$n.json
  $haze render "$scene" --integrator photonmapper -D res="$res" --spp "$spp" \
    -P volumeEstimate=march -P globalPhotons=$n -P volumePhotons=$n "$@" -o "$img" --stats "$stats" -q
  secs=$(grep -o '"render_seconds": [0-9.e+-]*' "$stats" | cut -d' ' -f2)
  $haze diff "$img" "$ref" --json out/conv-$n-diff.json > /dev/null
  d=out/conv-$n-diff.json
  get() { grep -o "\"$1\": [0-9.e+-]*" "$d" | head -1 | cut -d' ' -f2; }
  printf "| %s | %.2f | %.5f | %.5f | %+.5f |\n" "$n" "$secs" "$(get rmse)" "$(get relMSE)" \
    "$(get meanBias)"
done
