#!/usr/bin/env bash
# A run on 2 ranks with checkpoints, and a restart of its first checkpoint
# on 4 ranks: the restarted run ends where the uninterrupted one does, within
# 1e-5 l0 and 1e-4 max |p|. Not bit-identical: the restart rebuilds the
# neighbour lists at the checkpointed positions instead of the last
# search's (an O(dt^2) change of the first step's explicit forces) and on
# another decomposition; measured 1.2e-7 l0 and 6e-7 max |p| after 111
# steps (docs/distributed.md).
# usage: check_restart.sh MPS MPIEXEC CASE L0 OUT_DIR
set -euo pipefail
mps=$1 mpiexec=$2 case=$3 l0=$4 out=$5
here=$(cd "$(dirname "$0")" && pwd)
opts=(--set simulation.end_time=0.1 --set output.checkpoint_interval=0.05)
rm -rf "$out"
mkdir -p "$out"
"$mpiexec" --oversubscribe -np 2 "$mps" run "$case" --out "$out/full" "${opts[@]}" > "$out/full.log"
cp -r "$out/full" "$out/restarted"
first=$(ls "$out/restarted"/checkpoint_0*.bin | head -1)
"$mpiexec" --oversubscribe -np 4 "$mps" run "$case" --out "$out/restarted" "${opts[@]}" \
  --restart "$first" > "$out/restarted.log"
grep -q "restart from" "$out/restarted/log.txt"
/usr/bin/python3 "$here/compare_runs.py" "$out/full" "$out/restarted" --l0 "$l0" \
  --pos-tol 1e-5 --p-tol 1e-4
