#!/usr/bin/env bash
# fuzz/run.sh BUILD SECONDS [TARGET...]: runs each libFuzzer target (default: all five)
# for SECONDS on one core, from its seed corpus (fuzz/seeds/TARGET, plus the shipped
# scenes and test scenes for `scene`), growing a working corpus under out/fuzz/TARGET.
# A crash, leak, sanitizer report or hang (10 s per input) stops the target and leaves
# the input in out/fuzz/findings/; copy it to tests/fuzz-regressions/TARGET/ so that
# `make test` replays it. Prints the CPU seconds each target ran clean.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1
secs=$2
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene vol mesh cli serialized)
mkdir -p out/fuzz/findings
status=0
for t in "${targets[@]}"; do
  corpus=out/fuzz/$t
  mkdir -p "$corpus"
  seeds=(fuzz/seeds/$t)
  if [ "$t" = scene ]; then seeds+=(scenes tests/data); fi
  [ -d "tests/fuzz-regressions/$t" ] && seeds+=("tests/fuzz-regressions/$t")
  start=$(date +%s)
  if "$build/fuzz/${t}_fuzz" -max_total_time="$secs" -timeout=10 -rss_limit_mb=4096 \
      -max_len=65536 -artifact_prefix="out/fuzz/findings/$t-" -print_final_stats=1 \
      "$corpus" "${seeds[@]}" > "out/fuzz/$t.log" 2>&1; then
    echo "fuzz: $t ran clean for $(( $(date +%s) - start )) s ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "out/fuzz/$t.log" | grep -o '[0-9]*$') inputs)"
  else
    echo "fuzz: $t FOUND something after $(( $(date +%s) - start )) s: see out/fuzz/$t.log and out/fuzz/findings/"
    status=1
  fi
done
exit $status
