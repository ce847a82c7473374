#!/usr/bin/env bash
# One case on one process (our PCG, then PETSc) and on several MPI ranks;
# the last frames must hold the same particles, at the same positions and
# pressures within tolerances (see tests/mpi/compare_runs.py and
# docs/distributed.md for why these).
# usage: check_distributed_run.sh MPS MPIEXEC CASE L0 STEPS POS_TOL P_TOL OUT_DIR NP [NP ...]
# (POS_TOL in l0, P_TOL in max |p| of the one-process run)
set -euo pipefail
mps=$1 mpiexec=$2 case=$3 l0=$4 steps=$5 pos_tol=$6 p_tol=$7 out=$8
shift 8
here=$(cd "$(dirname "$0")" && pwd)
# A PPE solved to 1e-10: solutions differ by at most ~cond(A) x 1e-10, cond ~ 1e4.
opts=(--set simulation.max_steps="$steps" --set ppe.tolerance=1e-10 --set output.checkpoint_interval=0)
tol=(--l0 "$l0" --pos-tol "$pos_tol" --p-tol "$p_tol")
rm -rf "$out"
mkdir -p "$out"
"$mps" run "$case" --out "$out/serial_cg" --set ppe.solver=cg "${opts[@]}" > "$out/serial_cg.log"
"$mps" run "$case" --out "$out/serial_petsc" --set ppe.solver=petsc "${opts[@]}" > "$out/serial_petsc.log"
/usr/bin/python3 "$here/compare_runs.py" "$out/serial_cg" "$out/serial_petsc" "${tol[@]}"
for np in "$@"; do
  "$mpiexec" --oversubscribe -np "$np" "$mps" run "$case" --out "$out/np$np" "${opts[@]}" \
    > "$out/np$np.log"
  /usr/bin/python3 "$here/compare_runs.py" "$out/serial_cg" "$out/np$np" "${tol[@]}" \
    --json "$out/np$np.json"
done
