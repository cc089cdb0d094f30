#!/usr/bin/env bash
# check-scenes.sh: load every Mitsuba scene under a folder with haze, render the
# ones that load at 1 spp, and print one table row per scene; with --compare, also
# volpath against the photon mapper at equal time.
#
# Usage: tools/check-scenes.sh [--haze PATH] [--size WxH] [--res N] [--time S]
#                              [--defines FILE] [--compare S [--reference S]] [--markdown] DIR
#   --haze PATH     haze binary (default: $HAZE, else build/haze beside this script's folder)
#   --size WxH      film size of every render (haze render --size; default 64x64; 0 keeps
#                   each scene's own size)
#   --res N         pass -D res=N -D resx=N -D resy=N to haze (for scenes that size their
#                   film with one of these variables)
#   --time S        time limit of the 1 spp check render in seconds (default 5)
#   --defines FILE  the scene parameters their authors give on Mitsuba's command line:
#                   lines "SCENE name=value ...", SCENE relative to DIR; '#' starts a
#                   comment. Each name=value is passed as -D name=value for that scene
#   --compare S     for each scene that renders: a reference by volpath for --reference
#                   seconds (default 30 x S), then volpath and the photon mapper (each
#                   with its default parameters: --integrator) for S seconds each, and
#                   the relMSE of each against the reference (haze diff). The reference's
#                   own noise is in both figures
#   --markdown      print a Markdown table instead of aligned text
# What counts as a scene: a *.xml file with '<scene' in its first 40 lines. A file named
# by another file's <include filename="..."> is a fragment and is skipped. The include is
# resolved against the includer's folder and each folder above it, and a $name in it
# matches anything. Every scene runs `haze info` (timeout 60 s). A scene that loads then
# runs `haze render -o TMP.exr --spp 1 --time S -q` (timeout S+60 s).
# Columns:
#   scene     path relative to DIR
#   version   the version attribute of <scene> ('-' if it has none)
#   loads     yes if `haze info` exited 0
#   warnings  lines of `haze info` stderr that start with 'warning:' or contain ': warning'
#   renders   yes if the render exited 0 and wrote the image; no if not; '-' if not loaded
#   problem   the first missing plugin as element/type (e.g. bsdf/roughconductor),
#             'texture' for "textures are not supported", else the first 60 characters
#             of haze's error without its FILE:LINE: prefix. 'crash (status N)' if haze
#             exited with a status other than 0 or 2, 'timeout' if it ran too long. Render
#             problems start with 'render'. '-' if there was no problem
#   seconds   wall time of load plus the 1 spp render
#   volpath, photonmapper (with --compare)  relMSE at S seconds against the reference,
#             '-' if not compared or a render failed
# The last line gives the counts: N scenes, N load, N render. Exit status: 0 once the
# table is printed, 1 for bad usage or a missing haze binary.
set -u

die() { printf 'check-scenes.sh: %s\n' "$1" >&2; exit 1; }
haze=${HAZE:-$(dirname "$0")/../build/haze}
res='' tlimit=5 markdown=0 dir='' size=64x64 definesFile='' compare='' reftime=''
while [ $# -gt 0 ]; do
  case $1 in
    --haze) [ $# -ge 2 ] || die "--haze needs a path"; haze=$2; shift 2 ;;
    --res) [[ ${2:-} =~ ^[1-9][0-9]*$ ]] || die "--res needs a positive whole number"; res=$2; shift 2 ;;
    --time) if ! [[ ${2:-} =~ ^([0-9]+\.?[0-9]*|\.[0-9]+)$ ]] || ! awk -v t="$2" 'BEGIN { exit !(t > 0) }'
            then die "--time needs a positive number of seconds"; fi; tlimit=$2; shift 2 ;;
    --size) [[ ${2:-} =~ ^(0|[1-9][0-9]*x[1-9][0-9]*)$ ]] || die "--size needs WxH or 0"; size=$2; shift 2 ;;
    --defines) [ -f "${2:-}" ] || die "--defines needs a file"; definesFile=$2; shift 2 ;;
    --compare|--reference)
      if ! [[ ${2:-} =~ ^([0-9]+\.?[0-9]*|\.[0-9]+)$ ]] || ! awk -v t="$2" 'BEGIN { exit !(t > 0) }'
      then die "$1 needs a positive number of seconds"; fi
      if [ "$1" = --compare ]; then compare=$2; else reftime=$2; fi; shift 2 ;;
    --markdown) markdown=1; shift ;;
    -h|--help) sed -n '2,/^set -u/{/^set -u/d;s/^# \{0,1\}//;p;}' "$0"; exit 0 ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) [ -z "$dir" ] || die "give one DIR"; dir=$1; shift ;;
  esac
done
[ -n "$dir" ] || die "usage: check-scenes.sh [--haze PATH] [--size WxH] [--res N] [--time S] [--defines FILE] [--compare S [--reference S]] [--markdown] DIR"
[ -z "$reftime" ] || [ -n "$compare" ] || die "--reference needs --compare"
[ -n "$reftime" ] || reftime=$(awk -v t="${compare:-0}" 'BEGIN { print 30 * t }')
[ -d "$dir" ] || die "'$dir' is not a folder"
[ -x "$haze" ] || die "haze binary '$haze' is not executable (use --haze PATH or HAZE=PATH)"
defs=(); [ -z "$res" ] || defs=(-D "res=$res" -D "resx=$res" -D "resy=$res")
sizeopt=(); [ "$size" = 0 ] || sizeopt=(--size "$size")
dir=${dir%/}
tmp=$(mktemp -d) || die "mktemp failed"
trap 'rm -rf "$tmp"' EXIT; trap 'exit 130' INT TERM
warn_re='^warning:|: warning'

# All xml files (relative to DIR); the patterns of the files they include.
xmls=()
while IFS= read -r -d '' f; do f=${f#"$dir"}; xmls+=("${f#/}"); done \
  < <(find "$dir" -type f -name '*.xml' -print0 | sort -z)
for rel in ${xmls[@]+"${xmls[@]}"}; do
  d=$(dirname "$rel")
  grep -o '<include[^>]*>' "$dir/$rel" 2>/dev/null \
    | sed -nE "s/.*filename=[\"']([^\"']*)[\"'].*/\1/p" \
    | sed -E 's/\$[A-Za-z0-9_]+/*/g' \
    | awk -v d="$d" -v inc="$rel" '{
        n = split(d == "." ? "" : d, up, "/")
        for (k = n; k >= 0; k--) {              # the includer folder and each one above it
          p = ""; for (i = 1; i <= k; i++) p = p up[i] "/"; m = split(substr($0, 1, 1) == "/" ? "" : p $0, part, "/"); top = 0; ok = 1
          for (i = 1; i <= m; i++) {
            if (part[i] == "" || part[i] == ".") continue
            if (part[i] == "..") { if (top == 0) { ok = 0; break } top--; continue }
            s[++top] = part[i]
          }
          if (!ok || top == 0) continue; out = s[1]
          for (i = 2; i <= top; i++) out = out "/" s[i]; print inc "\t" out
        }
      }' >> "$tmp/includes"
done; touch "$tmp/includes"

is_included() {   # $1: path relative to DIR
  local inc pat
  while IFS=$'\t' read -r inc pat; do
    # shellcheck disable=SC2053  # $pat is a glob on purpose
    [ "$inc" != "$1" ] && [[ $1 == $pat ]] && return 0
  done < "$tmp/includes"
  return 1
}
problem_of() {    # $1: haze's stderr file, $2: exit status, $3: prefix for the problem
  local line msg p
  case $2 in 2) ;; 124) printf '%stimeout' "$3"; return ;;
    *) printf '%scrash (status %s)' "$3" "$2"; return ;; esac
  line=$(grep -v -E "$warn_re" "$1" | grep -v '^[[:space:]]*$' | head -n 1)
  msg=$(printf '%s\n' "$line" | awk '{ if (match($0, /:[0-9]+: /)) $0 = substr($0, RSTART + RLENGTH); print }')
  p=$(printf '%s\n' "$msg" | sed -nE "s/.*(unsupported|unknown) ([A-Za-z0-9_]+) type '([^']+)'.*/\2\/\3/p" | head -n 1)
  if [ -n "$p" ]; then msg=$p
  elif [[ $msg == *"textures are not supported"* ]]; then msg=texture
  else msg=${msg:0:60}; [ -n "$msg" ] || msg="exit status 2, no message"
  fi
  printf '%s%s' "$3" "$msg"
}

# relmse INTEGRATOR SECONDS OUT REF SCENE: renders SCENE with INTEGRATOR for SECONDS into
# OUT and prints its relMSE against REF (nothing to compare when REF is empty: prints
# "ok"), or "fail".
relmse() {
  rm -f "$3"
  (timeout -k 10 "$(awk -v t="$2" 'BEGIN { print t + 120 }')" "$haze" render "$5" -o "$3" \
    --integrator "$1" --time "$2" -q ${sizeopt[@]+"${sizeopt[@]}"} \
    ${sdefs[@]+"${sdefs[@]}"} > /dev/null 2>&1; exit $?) 2> /dev/null || { echo fail; return; }
  [ -s "$3" ] || { echo fail; return; }
  [ -n "$4" ] || { echo ok; return; }
  "$haze" diff "$3" "$4" --json "$tmp/diff.json" > /dev/null 2>&1 || { echo fail; return; }
  sed -nE 's/.*"relMSE": *([^,]*),.*/\1/p' "$tmp/diff.json" | awk '{ printf "%.4g", $1 }'
}

printf 'scene\tversion\tloads\twarnings\trenders\tproblem\tseconds\tvolpath\tphotonmapper\n' > "$tmp/rows"
n_scene=0 n_load=0 n_render=0
for rel in ${xmls[@]+"${xmls[@]}"}; do
  f=$dir/$rel
  head -n 40 "$f" 2>/dev/null | grep -q '<scene\([[:space:]>/]\|$\)' || continue
  is_included "$rel" && continue
  n_scene=$((n_scene + 1))
  [ -t 2 ] && printf 'checking %s\n' "$rel" >&2
  version=$(head -n 40 "$f" | tr '\r\n\t' '   ' \
    | sed -nE "s/.*<scene[[:space:]][^>]*version[[:space:]]*=[[:space:]]*[\"']([^\"']*)[\"'].*/\1/p")
  sdefs=(${defs[@]+"${defs[@]}"})
  if [ -n "$definesFile" ]; then
    while read -r name rest; do
      [ "$name" = "$rel" ] || continue
      for kv in $rest; do sdefs+=(-D "$kv"); done
    done < <(sed 's/#.*//' "$definesFile")
  fi
  t0=$(date +%s.%N)
  # The subshells keep bash's "Segmentation fault" notices out of the output.
  (timeout -k 10 60 "$haze" info "$f" ${sdefs[@]+"${sdefs[@]}"} > /dev/null 2> "$tmp/err"; exit $?) 2> /dev/null
  st=$?
  warnings=$(grep -c -E "$warn_re" "$tmp/err")
  loads=no renders=- problem=-
  if [ "$st" -eq 0 ]; then
    loads=yes; n_load=$((n_load + 1)); img=$tmp/image.exr; rm -f "$img"
    (timeout -k 10 "$(awk -v t="$tlimit" 'BEGIN { print t + 60 }')" "$haze" render "$f" -o "$img" \
      --spp 1 --time "$tlimit" -q ${sizeopt[@]+"${sizeopt[@]}"} ${sdefs[@]+"${sdefs[@]}"} > /dev/null 2> "$tmp/err"; exit $?) 2> /dev/null
    st=$?
    if [ "$st" -eq 0 ] && [ -s "$img" ]; then renders=yes; n_render=$((n_render + 1))
    elif [ "$st" -eq 0 ]; then renders=no problem="render: no image written"
    else renders=no problem=$(problem_of "$tmp/err" "$st" "render: ")
    fi
  else
    problem=$(problem_of "$tmp/err" "$st" "")
  fi
  secs=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  vp=- pm=-
  if [ -n "$compare" ] && [ "$renders" = yes ]; then
    [ -t 2 ] && printf '  comparing (%s s reference, %s s each)\n' "$reftime" "$compare" >&2
    vp=$(relmse volpath "$reftime" "$tmp/ref.exr" "" "$f")
    if [ "$vp" != fail ]; then
      pm=$(relmse photonmapper "$compare" "$tmp/pm.exr" "$tmp/ref.exr" "$f")
      vp=$(relmse volpath "$compare" "$tmp/vp.exr" "$tmp/ref.exr" "$f")
    fi
    [ "$vp" != fail ] || vp=- ; [ "$pm" != fail ] || pm=-
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "${rel//$'\t'/ }" "${version:--}" "$loads" \
    "$warnings" "$renders" "${problem//$'\t'/ }" "$secs" "$vp" "$pm" >> "$tmp/rows"
done

awk -F'\t' -v md="$markdown" -v nc="$([ -n "$compare" ] && echo 9 || echo 7)" '
  { for (i = 1; i <= NF; i++) { c[NR, i] = $i; if (length($i) > w[i]) w[i] = length($i) } }
  END {
    for (r = 1; r <= NR; r++) {
      line = ""
      for (i = 1; i <= nc; i++) {
        v = c[r, i]
        if (md && i == 6 && r > 1 && v != "-") { gsub(/`/, "\047", v); v = "`" v "`" }
        if (md) { gsub(/\|/, "\\|", v); line = line "| " v " " }
        else line = line sprintf("%-" w[i] "s", v) (i < nc ? "  " : "")
      }
      print (md ? line "|" : line)
      if (md && r == 1) print "|---|---|---|---:|---|---|---:" (nc > 7 ? "|---:|---:|" : "|")
    }
  }' "$tmp/rows" | sed 's/[[:space:]]*$//'
echo
printf '%d scenes, %d load, %d render\n' "$n_scene" "$n_load" "$n_render"
