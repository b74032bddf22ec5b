#!/usr/bin/env bash
# A Monte Carlo study as a Slurm job array: task I of an array of N tasks (indices 1..N) runs
# `upwash-lab montecarlo --part I/N` with the options given after this script, on the task's CPUs,
# and writes PARTS_DIR/montecarlo-part-I-of-N.json; `upwash-lab merge` then gives the study's result,
# the same as one montecarlo call with the same options.
#
#   job=$(sbatch --parsable --array=1-32 deploy/slurm/montecarlo.sbatch --runs 10000 --seed 7)
#   sbatch --dependency=afterok:"$job" --wrap "upwash-lab merge montecarlo-parts/*.json --json > montecarlo.json"
#
# Every task gets the same options (one sbatch line gives them). --array must be 1-N with no step
# (`%K` to throttle is fine). Environment: UPWASH_LAB the binary (default: upwash-lab on PATH);
# PARTS_DIR the folder (default: montecarlo-parts in the submission directory); PART_FILES=1 also
# writes each part's runs.csv and paths.csv (PARTS_DIR/files-I), so that `merge --out DIR` can write
# the study's. Do not pass --out yourself: every task would write the same folder.
#SBATCH --job-name=upwash-montecarlo
#SBATCH --array=1-32
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=montecarlo-%A_%a.log
set -euo pipefail

: "${SLURM_ARRAY_TASK_ID:?not a job-array task: submit with sbatch --array=1-N}"
part="$SLURM_ARRAY_TASK_ID"
parts="${SLURM_ARRAY_TASK_COUNT:?}"
if [ "${SLURM_ARRAY_TASK_MIN:-1}" -ne 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$parts}" -ne "$parts" ]; then
  echo "montecarlo.sbatch: --array must be 1-N without a step (have ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX}," \
    "$parts tasks)" >&2
  exit 2
fi
dir="${PARTS_DIR:-montecarlo-parts}"
mkdir -p "$dir"
# std::thread::hardware_concurrency() sees the whole node, not the task's allocation: pass it on.
extra=(--threads "${SLURM_CPUS_PER_TASK:-1}")
for arg in "$@"; do case "$arg" in --threads | --threads=*) extra=() ;; esac; done
[ "${PART_FILES:-0}" = 1 ] && extra+=(--out "$dir/files-$part" --no-plot)
exec "${UPWASH_LAB:-upwash-lab}" montecarlo "${extra[@]}" --part "$part/$parts" \
  --part-file "$dir/montecarlo-part-$part-of-$parts.json" "$@"
