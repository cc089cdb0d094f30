#!/usr/bin/env bash
# Memory estimate against the measured peak (issue 7): renders every shipped scene at
# 64x64, 1 spp, with 1 M photons asked for in each of the three maps, once with each
# volume estimate, and prints a markdown table of memory_estimate_mib / peak_memory_mib
# from --stats. The estimate is what --max-memory is checked against; it must be above
# the peak. Environment: HAZE (the binary, default build/haze).
set -euo pipefail
cd "$(dirname "$0")/.."
haze=${HAZE:-build/haze}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| scene | beam: estimate / peak (MiB) | march: estimate / peak (MiB) |"
echo "|---|---|---|"
for scene in scenes/*.xml; do
  row="| $(basename "$scene" .xml) |"
  for est in beam march; do
    "$haze" render "$scene" -D res=64 -D spp=1 --integrator photonmapper \
      -P volumeEstimate=$est -P volumePhotons=1000000 -P globalPhotons=1000000 \
      -P causticPhotons=1000000 -q --stats "$tmp/s.json" -o "$tmp/m.exr"
    row+=$(python3 - "$tmp/s.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
e, p = s["memory_estimate_mib"], s["peak_memory_mib"]
print(f" {e:.0f} / {p:.0f} ({e / p:.2f}x) |", end="")
PY
)
  done
  echo "$row"
done
