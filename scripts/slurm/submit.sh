#!/usr/bin/env bash
# Submits a vesphase sweep to Slurm: the job array of scripts/slurm/sweep-array.sbatch over the
# shared results folder, and a job that runs `vesphase plot` once every task has ended
# (--dependency=afterany: also after failed, cancelled or timed-out tasks, so the figure shows
# whatever is finished).
#
#   scripts/slurm/submit.sh SPEC RESULTS [ARRAY] [SBATCH OPTIONS...]
#
# ARRAY is a task count (4) or a Slurm --array range (0-3, 0-15%4); default: the sbatch file's.
# Further arguments go to the array's sbatch, e.g. --cpus-per-task=8 --time=12:00:00
# --partition=long. Re-running the same command after tasks were killed finishes what is left.
# The binary: $VESPHASE, else `vesphase` on PATH, else target/release/vesphase of this
# checkout; it is passed to the jobs as an absolute path. Prints the two job ids:
#
#   array job <id>: ...
#   plot job <id>: ...
set -euo pipefail
if [[ $# -lt 2 ]]; then
    echo "usage: $0 SPEC RESULTS [ARRAY] [SBATCH OPTIONS...]" >&2
    exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
spec=$(realpath -m "$1")
results=$(realpath -m "$2")
shift 2
array=()
if [[ $# -gt 0 && $1 != -* ]]; then
    if [[ $1 =~ ^[0-9]+$ ]]; then
        array=(--array="0-$(($1 - 1))")
    else
        array=(--array="$1")
    fi
    shift
fi
if [[ ! -r $spec ]]; then
    echo "$0: $spec: cannot read the sweep file" >&2
    exit 2
fi
# The sweep's results folder is RESULTS/<name>; the name is the sweep file's top-level "name"
# (the only "name" field a sweep file has).
name=$(sed -n 's/.*"name"[[:space:]]*:[[:space:]]*"\([A-Za-z0-9_-]*\)".*/\1/p' "$spec" | head -n 1)
if [[ -z $name ]]; then
    echo "$0: $spec: no \"name\" field" >&2
    exit 2
fi
if [[ -z "${VESPHASE:-}" ]]; then
    VESPHASE=$(command -v vesphase || echo "$here/../../target/release/vesphase")
fi
if [[ ! -x $VESPHASE ]]; then
    echo "$0: $VESPHASE: no vesphase binary (build it with cargo build --release, or set VESPHASE)" >&2
    exit 2
fi
VESPHASE=$(realpath "$VESPHASE")
export VESPHASE
mkdir -p "$results"

array_job=$(sbatch --parsable "${array[@]}" "$@" "$here/sweep-array.sbatch" "$spec" "$results")
array_job=${array_job%%;*}
echo "array job $array_job: $VESPHASE sweep $spec --results $results"
printf -v plot_cmd 'exec %q plot %q' "$VESPHASE" "$results/$name"
plot_job=$(sbatch --parsable --dependency="afterany:$array_job" --job-name=vesphase-plot \
    --ntasks=1 --cpus-per-task=1 --time=00:10:00 --output="vesphase-plot-%j.out" \
    --wrap="$plot_cmd")
plot_job=${plot_job%%;*}
echo "plot job $plot_job: $VESPHASE plot $results/$name, after every task of $array_job ends"
echo "watch it with: $VESPHASE status $results/$name   (and squeue -j $array_job,$plot_job)"
