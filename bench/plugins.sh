#!/usr/bin/env bash
# `bench/plugins.sh`: haze's own plugin test scenes (scenes/plugins/*.xml, one or a few
# plugins each), rendered by volpath and by the photon mapper at equal time beside a
# volpath reference, into docs/plugins/ (PNGs and the static page index.html) and the
# table between the plugins markers of docs/results.md.
#
#   bench/plugins.sh [--page-only] [SCENE...]
# Environment: PLUGIN_SECONDS (per integrator, default 10), PLUGIN_REF_SPP (1024),
# HAZE (the binary, build/haze). --page-only: the page and table from the last runs.
# A scene that only photons can render (a collimated beam) has "photons" as its fourth
# field: its reference is the photon mapper for PLUGIN_REF_FACTOR (default 16) times
# PLUGIN_SECONDS, and volpath's image shows what it sees (black).
set -euo pipefail
cd "$(dirname "$0")/.."
T=${PLUGIN_SECONDS:-10}
REF_SPP=${PLUGIN_REF_SPP:-1024}
REF_FACTOR=${PLUGIN_REF_FACTOR:-16}
haze=${HAZE:-build/haze}
page_only=
if [ "${1:-}" = --page-only ]; then page_only=1; shift; fi

# name|title|what it shows[|photons]
SCENES=(
  "rough-metals|Rough conductors|Gold (Beckmann, alpha 0.1), copper (GGX, alpha 0.3) and aluminium with anisotropic GGX roughness (alphaU 0.05, alphaV 0.4), on a checkerboard-textured floor."
  "rough-dielectrics|Rough dielectric, plastic and diffuse|Rough glass (GGX, alpha 0.15), a rough blue plastic, an Oren-Nayar clay (alpha 0.8) and a Lambertian sphere of the same albedo."
  "textures-meshes|Textures and serialized meshes|A torus from a Mitsuba .serialized file with a bitmap on its uvs, a rough plastic cube with the bitmap repeated, a sphere with a scaled checkerboard."
  "bump-maps|Bump maps|A ring pattern as displacement: raised on a rough gold sphere and a rough plastic cube, pressed in (a negative scale) on a diffuse disk."
  "lasers|Collimated beams|Three coloured collimated beams in thin fog, ending on a bump-mapped floor. Only photons carry a collimated beam's light: volpath, like Mitsuba's path tracers, renders it black.|photons"
)
# The scenes to render (all, or those named); the table and page always show all.
RUN=("${SCENES[@]}")
if [ $# -gt 0 ]; then
  RUN=()
  for s in "${SCENES[@]}"; do
    for want in "$@"; do [ "${s%%|*}" = "$want" ] && RUN+=("$s"); done
  done
fi

mkdir -p docs/plugins out/plugins
for s in "${RUN[@]}"; do
  name=${s%%|*}
  scene=scenes/plugins/$name.xml
  o=out/plugins/$name
  [ -n "$page_only" ] && continue
  if [ "${s##*|}" = photons ]; then
    echo "plugins: $name (photon mapper reference, $((REF_FACTOR * T)) s, then $T s each)" >&2
    $haze render "$scene" --integrator photonmapper -P glossySamples=4 --time $((REF_FACTOR * T)) \
      -q -o "$o-reference.exr" -o "docs/plugins/$name-reference.png"
  else
    echo "plugins: $name (reference $REF_SPP spp, then $T s each)" >&2
    $haze render "$scene" --integrator volpath --spp "$REF_SPP" -q -o "$o-reference.exr" \
      -o "docs/plugins/$name-reference.png"
  fi
  $haze render "$scene" --integrator volpath --time "$T" -q -o "$o-volpath.exr" \
    -o "docs/plugins/$name-volpath.png" --stats "$o-volpath.json"
  $haze render "$scene" --integrator photonmapper -P glossySamples=4 --time "$T" -q \
    -o "$o-photonmapper.exr" -o "docs/plugins/$name-photonmapper.png" --stats "$o-photonmapper.json"
  for i in volpath photonmapper; do
    $haze diff "$o-$i.exr" "$o-reference.exr" | awk '/^relMSE:/ { print $2 }' > "$o-$i.relmse"
  done
done

# The table, for docs/results.md and the page.
table() {
  echo "| scene | volpath relMSE | photon mapper relMSE | seconds each |"
  echo "|---|---|---|---|"
  for s in "${SCENES[@]}"; do
    IFS='|' read -r name title _ ref <<< "$s"
    o=out/plugins/$name
    vp=$(cat "$o-volpath.relmse")
    # A black image scores low where the reference is dark: say what it is instead.
    [ "$ref" = photons ] && vp="black (it cannot reach a collimated beam)"
    echo "| $title | $vp | $(cat "$o-photonmapper.relmse") | $T |"
  done
}
table > out/plugins-table.md

begin="<!-- plugins-page:begin -->" end="<!-- plugins-page:end -->"
{
  echo "$begin"
  echo "\`bench/plugins.sh\`: scenes/plugins/*.xml at 240x160, $T s per integrator on $(nproc) cores"
  echo "(the photon mapper with glossySamples 4), against volpath at $REF_SPP spp (collimated"
  echo "beams: against the photon mapper for $REF_FACTOR x $T s; volpath cannot see them). Images:"
  echo "docs/plugins/index.html."
  echo
  cat out/plugins-table.md
  echo "$end"
} > out/plugins-block.md
bench/results-block.sh "$begin" "$end" out/plugins-block.md "### Plugin test scenes at equal time"

html() { sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g'; }
{
  cat <<'HEAD'
<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>haze: plugin test scenes</title>
<style>
body { font-family: sans-serif; margin: 2em; max-width: 80em; }
figure { display: inline-block; margin: 0 1em 1em 0; }
figcaption { font-size: 90%; }
img { image-rendering: pixelated; }
</style>
</head>
<body>
<h1>haze: plugin test scenes</h1>
<p>Scenes of haze's own, one or a few Mitsuba plugins each (<code>scenes/plugins/</code>),
rendered by <code>bench/plugins.sh</code>: a volpath reference, and volpath and the photon
mapper at equal time. The <a href="../gallery/index.html">gallery</a> shows the seed's
scenes.</p>
HEAD
  for s in "${SCENES[@]}"; do
    IFS='|' read -r name title what ref <<< "$s"
    o=out/plugins/$name
    echo "<h2>$(echo "$title" | html)</h2>"
    echo "<p>$(echo "$what" | html)</p>"
    for i in reference volpath photonmapper; do
      cap=$i
      [ "$i" != reference ] && cap="$i, $T s, relMSE $(cat "$o-$i.relmse")"
      [ "$i" = volpath ] && [ "$ref" = photons ] && cap="volpath, $T s: black, as in Mitsuba"
      [ "$i" = reference ] && cap="volpath reference, $REF_SPP spp"
      [ "$i" = reference ] && [ "$ref" = photons ] &&
        cap="photon mapper reference, $((REF_FACTOR * T)) s"
      echo "<figure><img src=\"$name-$i.png\" width=\"240\" height=\"160\" alt=\"$name, $i\"><figcaption>$cap</figcaption></figure>"
    done
  done
  echo "</body>"
  echo "</html>"
} > docs/plugins/index.html
echo "plugins: docs/plugins/index.html, table in docs/results.md" >&2
