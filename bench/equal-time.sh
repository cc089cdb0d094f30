#!/usr/bin/env bash
# Equal-time comparison of the volume estimators (issue 4):
#   bench/equal-time.sh SCENE SECONDS [RES]
# Renders a long volpath reference once (cached under out/, keyed by the scene file's
# content, the resolution and the sample count), and a second, independent one to
# measure the reference's own noise; then renders the photon mapper with the march
# estimate, with the beam estimate, with photon beams, and volpath, SECONDS each with
# --time, and prints a table: estimator, photons (or beams) per pass, passes, seconds, RMSE, relMSE, and relMSE ratio
# of march to it (> 1: better than march); and both again with the reference's own noise
# (half the relMSE between the two references) taken off, since E[relMSE(X, ref)] is
# relMSE(X, truth) plus the reference's noise. A second table gives each run's time split
# (tracing, kd-trees, radii and query structure, camera rays; issue 19).
#
# Environment: REF_SPP (default 16384), MARCH_SPP / BEAM_SPP / BEAMS_SPP (samples per
# pixel per photon pass, default 4: -D spp and -P passSamples), MARCH_PARAMS /
# BEAM_PARAMS / BEAMS_PARAMS (extra "-P name=value" arguments), NO_BEAMS (set: leave
# photon beams out), THREADS, NO_VOLPATH (set: leave volpath out), REF_ONLY (set: only make sure the references
# exist), HAZE (the binary, default build/haze), REF_A and REF_B (two images to use as
# the references instead of volpath's, e.g. long progressive-beams renders where volpath
# does not converge). Besides the table, out/eq-NAME-SECONDS.tsv holds the same figures and the
# image paths, for bench/gallery.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=$1
T=$2
res=${3:-64}
ref_spp=${REF_SPP:-16384}
threads=${THREADS:-$(nproc)}
haze=${HAZE:-build/haze}
mkdir -p out
name=$(basename "$scene" .xml)
key=$(sha1sum < "$scene" | cut -c1-12)
refA=${REF_A:-out/ref-$name-$key-$res-$ref_spp-a.pfm}
refB=${REF_B:-out/ref-$name-$key-$res-$ref_spp-b.pfm}
for r in "$refA" "$refB"; do
  if [ ! -f "$r" ]; then
    seed=1; [ "$r" = "$refB" ] && seed=2
    echo "rendering the volpath reference $r ($ref_spp spp)..." >&2
    $haze render "$scene" --integrator volpath -D res="$res" --spp "$ref_spp" --seed $seed \
      --threads "$threads" -o "$r" -q
  fi
done
[ -n "${REF_ONLY:-}" ] && exit 0
json() { grep -o "\"$2\": [0-9.e+-]*" "$1" | head -1 | cut -d' ' -f2; }
$haze diff "$refB" "$refA" --json out/eq-refnoise.json > /dev/null
floor=$(awk -v r="$(json out/eq-refnoise.json relMSE)" 'BEGIN { printf "%.6f", r / 2 }')

run() {  # label, then haze render arguments
  local label=$1
  shift
  local img=out/eq-$name-$label-$T.pfm st=out/eq-$name-$label-$T.json
  $haze render "$scene" -D res="$res" --time "$T" --threads "$threads" "$@" -o "$img" \
    --stats "$st" -q
  $haze diff "$img" "$refA" --json out/eq-diff.json > /dev/null
  local photons
  photons=$(json "$st" volumePhotons)
  [ "$label" = beams ] && photons=$(json "$st" beams)
  echo "$label $(json "$st" passes) $(json "$st" render_seconds) $(json out/eq-diff.json rmse)" \
    "$(json out/eq-diff.json relMSE) ${photons:--}"
}
# shellcheck disable=SC2086
march=$(run march --integrator photonmapper -D spp="${MARCH_SPP:-4}" \
  -P passSamples="${MARCH_SPP:-4}" -P volumeEstimate=march ${MARCH_PARAMS:-})
# shellcheck disable=SC2086
beam=$(run beam --integrator photonmapper -D spp="${BEAM_SPP:-4}" \
  -P passSamples="${BEAM_SPP:-4}" -P volumeEstimate=beam ${BEAM_PARAMS:-})
beams=
# shellcheck disable=SC2086
[ -z "${NO_BEAMS:-}" ] && beams=$(run beams --integrator photonmapper -D spp="${BEAMS_SPP:-4}" \
  -P passSamples="${BEAMS_SPP:-4}" -P volumeEstimate=beams ${BEAMS_PARAMS:-})
vp=
[ -z "${NO_VOLPATH:-}" ] && vp=$(run volpath --integrator volpath)
marchRel=$(echo "$march" | cut -d' ' -f5)
tsv=out/eq-$name-$T.tsv
{
  echo "reference $refA $ref_spp $floor $res"
  for line in "$march" "$beam" ${beams:+"$beams"} ${vp:+"$vp"}; do
    echo "$line out/eq-$name-$(echo "$line" | cut -d' ' -f1)-$T.pfm"
  done
} > "$tsv"
echo
refName="volpath $ref_spp spp"
[ -n "${REF_A:-}" ] && refName="$refA and $refB"
echo "$name, $T s per estimator, ${res}x${res}, reference $refName (its own noise adds ~$floor to every relMSE), $threads threads"
echo "march: ${MARCH_SPP:-4} spp per pass ${MARCH_PARAMS:-}; beam: ${BEAM_SPP:-4} spp per pass ${BEAM_PARAMS:-}; beams: ${BEAMS_SPP:-4} spp per pass ${BEAMS_PARAMS:-}"
echo
echo "| estimator | volume photons (beams) per pass | passes | seconds | RMSE | relMSE | march relMSE / this | relMSE - reference noise | ratio, reference noise removed |"
echo "|---|---|---|---|---|---|---|---|---|"
for line in "$march" "$beam" ${beams:+"$beams"} ${vp:+"$vp"}; do
  read -r label passes secs rmse rel photons <<< "$line"
  [ "$label" = volpath ] && photons="-"
  awk -v l="$label" -v p="$photons" -v n="$passes" -v s="$secs" -v e="$rmse" -v r="$rel" \
    -v m="$marchRel" -v f="$floor" 'BEGIN { printf "| %s | %s | %d | %.1f | %.5f | %.6f | %.2f | %.6f | %.2f |\n", l, p, n, s, e, r, m / r, r - f, (m - f) / (r - f) }'
done
# The time split of each run (its --stats): photon tracing, the maps' kd-trees, the
# volume estimator's radii and query structure, and the rest, the camera rays.
echo
echo "| estimator | tracing (s) | kd-trees (s) | radii and structure (s) | camera (s) |"
echo "|---|---|---|---|---|"
for label in march beam ${beams:+beams} ${vp:+volpath}; do
  st=out/eq-$name-$label-$T.json
  awk -v l="$label" -v all="$(json "$st" render_seconds)" -v t="$(json "$st" photonTraceSeconds)" \
    -v k="$(json "$st" kdBuildSeconds)" -v b="$(json "$st" beamBuildSeconds)" \
    'BEGIN { printf "| %s | %.2f | %.2f | %.2f | %.2f |\n", l, t, k, b, all - t - k - b }'
done
