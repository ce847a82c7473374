#!/usr/bin/env bash
# On 2 ranks, as on one process: bad input exits 2 and writes nothing; a
# diverging run exits 3 and leaves its last good state (frame + checkpoint,
# gathered on rank 0); ppe.solver = "cg" is refused on several ranks.
# usage: check_exit_codes.sh MPS MPIEXEC DATA_DIR OUT_DIR
set -uo pipefail
mps=$1 mpiexec=$2 data=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
fail=0
expect() {  # expect CODE NAME ARGS...
  local want=$1 name=$2
  shift 2
  "$mpiexec" --oversubscribe -np 2 "$mps" "$@" > "$out/$name.log" 2>&1
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $name exited $got, expected $want"
    tail -5 "$out/$name.log"
    fail=1
  else
    echo "ok: $name exited $got"
  fi
}
expect 2 bad_input run "$data/bad_cases/nan_gravity.toml" --out "$out/bad"
if [ -e "$out/bad" ]; then echo "FAIL: bad input created $out/bad"; fail=1; fi
expect 2 cg_on_two_ranks run "$data/robustness/small_dam.toml" --out "$out/cg" --set ppe.solver=cg
grep -q 'ppe.solver = "cg" runs on one process' "$out/cg_on_two_ranks.log" ||
  { echo "FAIL: no message naming ppe.solver"; fail=1; }
expect 3 diverging run "$data/robustness/small_dam.toml" --out "$out/div" \
  --set ppe.max_iterations=1 --set ppe.max_failures=2 --set ppe.tolerance=1e-14
for f in particles.pvd checkpoint_latest.bin summary.json stats.csv; do
  [ -s "$out/div/$f" ] || { echo "FAIL: the diverged run left no $f"; fail=1; }
done
grep -q '"status": "diverged"' "$out/div/summary.json" ||
  { echo "FAIL: summary.json does not say diverged"; fail=1; }
exit $fail
