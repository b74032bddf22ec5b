#!/usr/bin/env bash
# upwash-lab as a user runs it: --help everywhere, bad input refused with one clear line and
# nothing written, and the documented output formats.
# usage: lab_cli_test.sh UPWASH_LAB SOURCE_DIR
set -uo pipefail
lab="$1"; src="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}

for sub in "" wake map sim compare tune montecarlo merge figures formation; do
  check "--help $sub" bash -c "'$lab' $sub --help | grep -qi usage"
done

# wake: the documented header and 15 significant digits.
printf 'x,y,z\n-27.432,9.144,2.16\n-27.432,-9.144,2.16\n' > "$tmp/points.csv"
"$lab" wake --points "$tmp/points.csv" > "$tmp/wake.csv"
check "wake header" test "$(head -1 "$tmp/wake.csv")" = "x,y,z,V_X,V_Y,V_Z,dCL,dCD"
check "wake rows" test "$(wc -l < "$tmp/wake.csv")" -eq 3
check "wake mirror dCD" bash -c "awk -F, 'NR==2{a=\$8} NR==3{b=\$8} END{exit !(a==b && a<0)}' '$tmp/wake.csv'"
check "wake --set changes the model" bash -c "! cmp -s '$tmp/wake.csv' <('$lab' wake --points '$tmp/points.csv' --set core_radius_b=0.2)"

# Bad input: one line naming the problem, non-zero exit, nothing on stdout.
printf 'x,y,z\n1,2,oops\n' > "$tmp/bad.csv"
out="$("$lab" wake --points "$tmp/bad.csv" 2>"$tmp/err")"; rc=$?
check "bad csv exit" test "$rc" -ne 0
check "bad csv stdout empty" test -z "$out"
check "bad csv names line" grep -q "bad.csv:2: 'oops' is not a number" "$tmp/err"
check "bad csv one line" test "$(wc -l < "$tmp/err")" -eq 1
"$lab" wake --points "$tmp/points.csv" --set nosuch=1 >/dev/null 2>"$tmp/err"; rc=$?
check "bad --set exit" test "$rc" -ne 0
check "bad --set named" grep -q "nosuch" "$tmp/err"
printf 'name: x\nfollowers:\n  - start: [-3b, 2.4b, 0.6b]\n    colour: red\n' > "$tmp/bad.yaml"
"$lab" sim --scenario "$tmp/bad.yaml" --out "$tmp/never" >/dev/null 2>"$tmp/err"; rc=$?
check "bad scenario exit" test "$rc" -ne 0
check "bad scenario message" grep -q "bad.yaml: followers\[0\].colour: unknown key" "$tmp/err"
check "bad scenario wrote nothing" test ! -e "$tmp/never"

# map: JSON optimum per side, mirror-symmetric; files written.
"$lab" map --x=-3b --step 0.05 --out "$tmp/map" --no-plot > "$tmp/map.json"
check "map json" /usr/bin/python3 -c "
import json,sys; j=json.load(open('$tmp/map.json')); o=j['optimum']
assert len(o)==2 and o[0]['y_b']>0>o[1]['y_b'] and abs(o[0]['y_b']+o[1]['y_b'])<1e-4, o
assert all(k in o[0] for k in ('y_b','z_b','dCD','dCL','reduction_pct')) and o[0]['reduction_pct']>0"
check "map csv" test -s "$tmp/map/map.csv"

# sim: the run folder layout.
printf 'name: short\nduration_s: 0.2\nfollowers:\n  - start: [-3b, 2.4b, 0.6b]\n' > "$tmp/short.yaml"
"$lab" sim --scenario "$tmp/short.yaml" --out "$tmp/run" --no-plot > /dev/null
for f in scenario.yaml poses.csv drag_samples.csv esc_commands.csv esc_state.csv summary.json; do
  check "run folder has $f" test -s "$tmp/run/$f"
done

# compare --json: the documented keys.
"$lab" compare --scenario "$tmp/short.yaml" --json > "$tmp/compare.json"
check "compare json" /usr/bin/python3 -c "
import json; j=json.load(open('$tmp/compare.json')); r=j['runs']
assert [x['start_b'] for x in r]==[[2.4,0.6],[2.6,0.7]], r
for x in r:
  for c in ('nr','classic','perturbation'):
    assert set(('converged','t_converge_s','final_b','overshoot_b','max_step_b','total_variation_b'))<=set(x[c]), x[c]"

# tune: the documented JSON keys, a tuned file that `sim --tuned` applies (tiny budgets: format only).
printf 'name: tune3s\nduration_s: 3\nfollowers:\n  - start: [-3b, 2.4b, 0.6b]\n' > "$tmp/tune3s.yaml"
"$lab" tune --algo ipio --repeats 2 --population 4 --iterations 1 --scenario "$tmp/tune3s.yaml" --no-check \
  --json --out "$tmp/tuned.yaml" > "$tmp/tune.json"
check "tune json" /usr/bin/python3 -c "
import json; j=json.load(open('$tmp/tune.json'))
assert j['algorithm']=='ipio' and len(j['repeats'])==2, j.keys()
for k in ('best_j','median_j','evaluations','wall_s','tuned','at_bounds'): assert k in j, k
assert all(len(r['best_j_per_iteration'])==2 for r in j['repeats'])
assert len(j['tuned']['q_diag'])==4 and len(j['tuned']['r_diag'])==10"
check "tuned file keys" bash -c "grep -q '^q_diag: \[' '$tmp/tuned.yaml' && grep -q '^r_diag: \[' '$tmp/tuned.yaml'"
"$lab" sim --scenario "$tmp/short.yaml" --tuned "$tmp/tuned.yaml" --out "$tmp/run_tuned" --no-plot > /dev/null
check "sim --tuned applies Q and R" /usr/bin/python3 -c "
import json,re
q=json.load(open('$tmp/tune.json'))['tuned']['q_diag']
text=open('$tmp/run_tuned/scenario.yaml').read()
m=re.search(r'q_diag: \[([^]]*)\]', text); got=[float(v) for v in m.group(1).split(',')]
assert all(abs(a/b-1)<1e-12 for a,b in zip(got,q)), (got,q)"
printf 'q_diag: [1, 2, 3]\nr_diag: [1]\n' > "$tmp/bad_tuned.yaml"
"$lab" sim --scenario "$tmp/short.yaml" --tuned "$tmp/bad_tuned.yaml" --out "$tmp/never2" >/dev/null 2>"$tmp/err"; rc=$?
check "bad tuned exit" test "$rc" -ne 0
check "bad tuned message" grep -q "bad_tuned.yaml: q_diag: expected a list of 4 numbers" "$tmp/err"
check "bad tuned one line" test "$(wc -l < "$tmp/err")" -eq 1
"$lab" tune --algo nosuch >/dev/null 2>"$tmp/err"; rc=$?
check "bad algo exit" test "$rc" -ne 0
check "bad algo named" grep -q "nosuch" "$tmp/err"
"$lab" tune --compare --repeats 2 --population 4 --iterations 1 --scenario "$tmp/short.yaml" --no-check --json \
  > "$tmp/tune_compare.json"
check "tune --compare json" /usr/bin/python3 -c "
import json; j=json.load(open('$tmp/tune_compare.json'))
assert sorted(j)==['ga','ipio','pio','pso'], sorted(j)
for a in j:
  for k in ('best_j','median_j','evaluations','wall_s'): assert k in j[a], (a,k)
  assert j[a]['best_j']<=j[a]['median_j'] and j[a]['evaluations']>0"

# montecarlo: the documented keys, every run converged inside the envelope, files written.
"$lab" montecarlo --runs 2 --json --out "$tmp/mc" --no-plot > "$tmp/mc.json"
check "montecarlo json" /usr/bin/python3 -c "
import json; j=json.load(open('$tmp/mc.json'))
assert j['runs']==2 and j['converged']==2 and j['envelope_violations']==0, j
assert set(('p50','p90','max'))<=set(j['t_converge_s']) and 0<j['t_converge_s']['p50']<=j['t_converge_s']['max']"
for f in runs.csv paths.csv montecarlo.json; do check "montecarlo out has $f" test -s "$tmp/mc/$f"; done
"$lab" montecarlo --runs 1 --y-range 0.1 3 >/dev/null 2>"$tmp/err"; rc=$?
check "montecarlo region outside the envelope refused" bash -c "test $rc -ne 0 && grep -q 'outside the envelope' '$tmp/err'"

# A bigger formation (v5, cut to 3 s): figures --scenario draws its formation figures through
# `formation`, whose formation.json holds the joint optimum, no worse than where the ESCs are; montecarlo
# takes it (starts around each nominal slot, wake model).
sed 's/^duration_s: .*/duration_s: 3/' "$src/deploy/scenarios/v5.yaml" > "$tmp/v5.yaml"
"$lab" figures --scenario "$tmp/v5.yaml" --out "$tmp/figv5" > "$tmp/figv5.txt" 2>/dev/null
check "figures --scenario v5: formation.json" /usr/bin/python3 -c "
import json; j=json.load(open('$tmp/figv5/data/formation_v5/formation.json'))
assert [f['depth'] for f in j['followers']]==[1,2,1,2], j['followers']
assert j['joint_total_saving_pct']>=j['end_total_saving_pct'], j"
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  for f in v5-formation.png v5-offsets.png; do check "figures --scenario v5: $f" test -s "$tmp/figv5/$f"; done
fi
"$lab" montecarlo --scenario "$tmp/v5.yaml" --runs 1 --json > "$tmp/mcv5.json"
check "montecarlo v5" /usr/bin/python3 -c "
import json; j=json.load(open('$tmp/mcv5.json'))
assert j['runs']==1 and j['envelope_violations']==0, j"
"$lab" montecarlo --scenario "$tmp/v5.yaml" --runs 1 --model table >/dev/null 2>"$tmp/err"; rc=$?
check "montecarlo v5 on the table refused" bash -c "test $rc -ne 0 && grep -q 'use the wake model' '$tmp/err'"

# montecarlo --part I/N, then merge: for N = 1, 3 and 7 the same JSON and files as one call, byte for
# byte once wall_s is removed (merge adds up the parts' wall times).
printf 'name: mc6s\nduration_s: 6\nfollowers:\n  - start: [-3b, 2.4b, 0.6b]\n  - start: [-3b, -2.6b, 0.7b]\n' \
  > "$tmp/mc6s.yaml"
mc=("$lab" montecarlo --scenario "$tmp/mc6s.yaml" --runs 14 --no-plot)  # and --seed 3
no_wall() { sed -E 's/"wall_s": ?[^,}]*//' "$1"; }
"${mc[@]}" --seed 3 --json --out "$tmp/mc_one" > "$tmp/mc_one.json"
for n in 1 3 7; do
  mkdir -p "$tmp/parts$n"
  for i in $(seq "$n"); do
    "${mc[@]}" --seed 3 --part "$i/$n" --part-file "$tmp/parts$n/$i.json" --out "$tmp/parts$n/out$i" > /dev/null 2>&1
  done
  # any order: the files newest first
  mapfile -t files < <(ls -t "$tmp/parts$n"/*.json)
  "$lab" merge "${files[@]}" --json --out "$tmp/merged$n" --no-plot > "$tmp/merged$n.json"
  check "merge of $n parts: json" cmp -s <(no_wall "$tmp/mc_one.json") <(no_wall "$tmp/merged$n.json")
  check "merge of $n parts: montecarlo.json" \
    cmp -s <(no_wall "$tmp/mc_one/montecarlo.json") <(no_wall "$tmp/merged$n/montecarlo.json")
  for f in runs.csv paths.csv; do check "merge of $n parts: $f" cmp -s "$tmp/mc_one/$f" "$tmp/merged$n/$f"; done
done
check "merge: json has the study's figures" /usr/bin/python3 -c "
import json; j=json.load(open('$tmp/merged7.json'))
assert j['runs']==14 and j['follower_runs']==28 and 0<j['converged']<14 and 'part' not in j, j"
check "parts are contiguous slices of runs.csv" cmp -s "$tmp/mc_one/runs.csv" \
  <(head -1 "$tmp/mc_one/runs.csv"; for i in 1 2 3; do tail -n +2 "$tmp/parts3/out$i/runs.csv"; done)
# deploy/slurm/montecarlo.sbatch as the tasks of `sbatch --array=1-3` run it (Slurm's variables set here).
for i in 1 2 3; do
  SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=3 \
    SLURM_CPUS_PER_TASK=2 UPWASH_LAB="$lab" PARTS_DIR="$tmp/slurm" PART_FILES=1 \
    "$src/deploy/slurm/montecarlo.sbatch" --scenario "$tmp/mc6s.yaml" --runs 14 --seed 3 > /dev/null 2>&1
done
"$lab" merge "$tmp"/slurm/*.json --json --out "$tmp/merged_slurm" --no-plot > "$tmp/merged_slurm.json"
check "sbatch array: json" cmp -s <(no_wall "$tmp/mc_one.json") <(no_wall "$tmp/merged_slurm.json")
check "sbatch array: paths.csv" cmp -s "$tmp/mc_one/paths.csv" "$tmp/merged_slurm/paths.csv"
(SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=3 UPWASH_LAB=false \
  "$src/deploy/slurm/montecarlo.sbatch" 2> "$tmp/err"); rc=$?
check "sbatch refuses a stepped array" bash -c "test $rc -eq 2 && grep -q 'without a step' '$tmp/err'"
refused() {  # refused NAME FILE_IN_MESSAGE MESSAGE PARTS...: merge fails with one line naming the file
  local name="$1" file="$2" msg="$3"; shift 3
  local out rc
  out="$("$lab" merge "$@" 2>"$tmp/err")"; rc=$?
  check "merge refuses $name" bash -c "test $rc -ne 0 && test -z '$out' && test \$(wc -l < '$tmp/err') -eq 1 &&
    grep -qF -- '$file' '$tmp/err' && grep -qF -- '$msg' '$tmp/err'"
}
p3="$tmp/parts3"
refused "a missing part" "montecarlo-part-2-of-3.json" "part 2/3 is missing" "$p3/1.json" "$p3/3.json"
"${mc[@]}" --seed 4 --part 2/3 --part-file "$tmp/seed4.json" > /dev/null 2>&1
check "a part without --out" test -s "$tmp/seed4.json"
refused "a part of another seed" "$tmp/seed4.json" "another study" "$p3/1.json" "$tmp/seed4.json" "$p3/3.json"
refused "a duplicated part" "$p3/2.json" "again" "$p3/1.json" "$p3/2.json" "$p3/2.json" "$p3/3.json"
refused "parts of two splits" "$tmp/parts7/2.json" "split two ways" "$p3/1.json" "$tmp/parts7/2.json"
sed 's/"converged":true/"converged":false/' "$p3/2.json" > "$tmp/damaged.json"
refused "a damaged part" "$tmp/damaged.json" "damaged" "$p3/1.json" "$tmp/damaged.json" "$p3/3.json"
head -c 500 "$p3/2.json" > "$tmp/cut.json"
refused "a cut-off part" "$tmp/cut.json" "damaged" "$p3/1.json" "$tmp/cut.json" "$p3/3.json"
refused "--out without the parts' paths" "$tmp/seed4.json" "no paths" --out "$tmp/never3" "$tmp/seed4.json"
"${mc[@]}" --seed 3 --part 4/3 >/dev/null 2>"$tmp/err"; rc=$?
check "montecarlo refuses --part 4/3" bash -c "test $rc -ne 0 && grep -q -- '--part' '$tmp/err'"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
