#!/usr/bin/env bash
# haze render --checkpoint/--resume/--passes and haze merge from the command line, and
# mpirun when haze is built with MPI: every route to an image gives the bytes of one
# uninterrupted process (PFM files have no metadata, so cmp compares the pixels).
# Usage: checkpoint_cli_test.sh HAZE_BINARY
set -u
haze=$1
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
out=
fail() { printf 'checkpoint_cli_test: %s\n' "$1" >&2; printf '%s\n' "$out" >&2; exit 1; }
scene=$root/tests/data/caustic.xml
# The photon mapper, 8 samples per pass (one round), 6 passes of about a tenth of a second.
base=(-D res=16 -D spp=8 --integrator photonmapper -P volumeEstimate=beams -P beamPhotons=20000
      -P globalPhotons=20000 -P causticPhotons=20000 -q)
common=("${base[@]}" --seed 5)

"$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/whole.pfm" -o "$tmp/whole.exr" \
  || fail "the uninterrupted render"

# Killed (SIGKILL) once it has checkpointed, then resumed: the same bytes.
"$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/never.pfm" \
  --checkpoint "$tmp/a.ckpt" --checkpoint-every 0 &
pid=$!
for _ in $(seq 200); do [ -f "$tmp/a.ckpt" ] && break; sleep 0.02; done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
[ -f "$tmp/a.ckpt" ] || fail "no checkpoint before the kill"
[ -f "$tmp/never.pfm" ] && echo "checkpoint_cli_test: the render ended before the kill"
ls -a "$tmp" | grep -q '\.tmp' && fail "a temporary file was left behind"
out=$("$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/resumed.pfm" \
  --resume "$tmp/a.ckpt" --preview "$tmp/preview.png" 2>&1) || fail "resume: status $?"
cmp -s "$tmp/whole.pfm" "$tmp/resumed.pfm" || fail "the resumed render differs"
[ -f "$tmp/preview.png" ] || fail "no preview image"
# Interrupted (SIGINT: it writes the finished samples and the checkpoint), then resumed.
"$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/int.pfm" --stats "$tmp/int.json" \
  --checkpoint "$tmp/b.ckpt" --checkpoint-every 0 &
pid=$!
for _ in $(seq 200); do [ -f "$tmp/b.ckpt" ] && break; sleep 0.02; done
kill -INT $pid 2>/dev/null
wait $pid || fail "the interrupted render's status"
grep -q '"interrupted": true' "$tmp/int.json" || echo "checkpoint_cli_test: SIGINT came too late"
"$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/resumed2.pfm" --resume "$tmp/b.ckpt" \
  || fail "resume after SIGINT"
cmp -s "$tmp/whole.pfm" "$tmp/resumed2.pfm" || fail "the render resumed after SIGINT differs"

# A checkpoint of another render is refused, with one line saying what differs.
out=$("$haze" render "$scene" "${base[@]}" --seed 6 --passes 0:6 -o "$tmp/x.pfm" \
  --resume "$tmp/a.ckpt" 2>&1)
[ $? -eq 2 ] || fail "resume with another seed should exit 2"
[ "$(wc -l <<< "$out")" -eq 1 ] || fail "resume with another seed: not one line"
grep -q "a.ckpt: .*seed is '5' there, '6' here" <<< "$out" || fail "the seed's message"
out=$("$haze" render "$scene" "${common[@]}" -P volumeEstimate=beam --passes 0:6 -o "$tmp/x.pfm" \
  --resume "$tmp/a.ckpt" 2>&1)
[ $? -eq 2 ] && grep -q "volumeEstimate is 'beams' there, 'beam' here" <<< "$out" \
  || fail "resume with another estimator"
head -c 1000 "$tmp/a.ckpt" > "$tmp/short.ckpt"
out=$("$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/x.pfm" \
  --resume "$tmp/short.ckpt" 2>&1)
[ $? -eq 2 ] && grep -q "short.ckpt: the checkpoint is truncated" <<< "$out" \
  || fail "a truncated checkpoint"
[ -f "$tmp/x.pfm" ] && fail "a refused resume wrote an image"

# Parts: passes 0:2, 2:3 and 5:1, merged from checkpoints (the same bytes) and from .exr
# images (within float rounding).
for r in 0:2 2:3 5:1; do
  "$haze" render "$scene" "${common[@]}" --passes $r -o "$tmp/part-${r/:/-}.exr" \
    --checkpoint "$tmp/part-${r/:/-}.ckpt" || fail "part $r"
done
out=$("$haze" merge "$tmp"/part-*.ckpt -o "$tmp/merged.pfm" --checkpoint "$tmp/merged.ckpt" 2>&1) \
  || fail "merge of checkpoints: status $?"
cmp -s "$tmp/whole.pfm" "$tmp/merged.pfm" || fail "the merge of checkpoints differs"
grep -q "passes 0:6, 48 samples per pixel, exact" <<< "$out" || fail "merge's summary"
out=$("$haze" merge "$tmp"/part-*.exr -o "$tmp/merged.exr" 2>&1) || fail "merge of images"
"$haze" diff "$tmp/merged.exr" "$tmp/whole.exr" --json "$tmp/d.json" > /dev/null || fail "diff"
rel=$(grep -o '"relMSE": [0-9.e+-]*' "$tmp/d.json" | cut -d' ' -f2)
awk -v r="$rel" 'BEGIN { exit !(r != "" && r < 1e-12) }' \
  || fail "the merge of images is not within float rounding (relMSE $rel)"
# A merged checkpoint resumes like the whole render's: nothing left to do.
out=$("$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/again.pfm" \
  --resume "$tmp/merged.ckpt" 2>&1) || fail "resume of the merged checkpoint"
cmp -s "$tmp/whole.pfm" "$tmp/again.pfm" || fail "the merged checkpoint resumed differs"
# Overlapping parts and parts of other renders are refused.
out=$("$haze" merge "$tmp/part-0-2.ckpt" "$tmp/part-0-2.ckpt" -o "$tmp/x.pfm" 2>&1)
[ $? -eq 2 ] && grep -q "holds pass 0, which" <<< "$out" || fail "overlapping parts"
"$haze" render "$scene" "${base[@]}" --seed 9 --passes 2:1 -o "$tmp/other.exr" || fail "other"
out=$("$haze" merge "$tmp/part-0-2.exr" "$tmp/other.exr" -o "$tmp/x.exr" 2>&1)
[ $? -eq 2 ] && grep -q "is not a part of the same render.*seed" <<< "$out" || fail "other render"

# MPI: 2 and 3 ranks give the bytes of one process (CI runs as root).
if "$haze" render --help | grep -q -- '--passes' && command -v mpirun > /dev/null &&
  ldd "$haze" | grep -q libmpi; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  for n in 2 3; do
    out=$(mpirun --oversubscribe -np $n "$haze" render "$scene" "${common[@]}" --threads 1 \
      --passes 0:6 -o "$tmp/mpi-$n.pfm" --checkpoint "$tmp/mpi-$n.ckpt" 2>&1) \
      || fail "mpirun -np $n: status $?"
    cmp -s "$tmp/whole.pfm" "$tmp/mpi-$n.pfm" || fail "mpirun -np $n differs from one process"
    # The ranks tracing each pass's photons together and splitting its rows.
    out=$(mpirun --oversubscribe -np $n "$haze" render "$scene" "${common[@]}" --threads 1 \
      --passes 0:6 --mpi-photons -o "$tmp/mpi-photons-$n.pfm" 2>&1) \
      || fail "mpirun -np $n --mpi-photons: status $?"
    cmp -s "$tmp/whole.pfm" "$tmp/mpi-photons-$n.pfm" \
      || fail "mpirun -np $n --mpi-photons differs from one process"
  done
  # A rank killed mid-render ends the job non-zero; its last checkpoint resumes, in one
  # process, to the bytes of the whole render.
  mpirun --oversubscribe -np 2 "$haze" render "$scene" "${common[@]}" --threads 1 --passes 0:6 \
    -o "$tmp/mpi-killed.pfm" --checkpoint "$tmp/mpi-kill.ckpt" --checkpoint-every 0 \
    > "$tmp/mpirun.log" 2>&1 &
  job=$!
  for _ in $(seq 300); do [ -f "$tmp/mpi-kill.ckpt" ] && break; sleep 0.02; done
  [ -f "$tmp/mpi-kill.ckpt" ] || fail "no checkpoint from the MPI job"
  rank=$(pgrep -n -f "mpi-kill.ckpt --checkpoint-every" | head -1)
  [ -n "$rank" ] && kill -9 "$rank"
  wait $job
  status=$?
  out=$(cat "$tmp/mpirun.log")
  if [ -f "$tmp/mpi-killed.pfm" ]; then
    echo "checkpoint_cli_test: the MPI job ended before a rank was killed"
  else
    [ $status -ne 0 ] || fail "mpirun exited 0 after a rank was killed"
  fi
  "$haze" render "$scene" "${common[@]}" --passes 0:6 -o "$tmp/mpi-resumed.pfm" \
    --resume "$tmp/mpi-kill.ckpt" || fail "resume of the killed MPI job's checkpoint"
  cmp -s "$tmp/whole.pfm" "$tmp/mpi-resumed.pfm" || fail "the killed MPI job, resumed, differs"
  # A job whose ranks fail exits non-zero (and does not hang).
  out=$(mpirun --oversubscribe -np 2 "$haze" render "$tmp/none.xml" -o "$tmp/x.pfm" 2>&1)
  [ $? -ne 0 ] || fail "mpirun with a failing rank exited 0"
  echo "checkpoint_cli_test: MPI checked with 2 and 3 ranks"
else
  echo "checkpoint_cli_test: haze is built without MPI; the MPI checks are skipped"
fi
echo "checkpoint_cli_test: ok"
