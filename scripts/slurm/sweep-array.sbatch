#!/usr/bin/env bash
# One task of a vesphase sweep run as a Slurm job array:
#
#   sbatch scripts/slurm/sweep-array.sbatch SPEC RESULTS
#
# (scripts/slurm/submit.sh submits it together with the job that redraws the phase diagram).
# Every task runs the same `vesphase sweep SPEC --results RESULTS` on the shared results folder;
# the point claims in RESULTS/<name>/points/<key>/claim.json divide the points among the tasks,
# so no task list is needed and the array size is only how many processes work at once. A task
# that the scheduler stops (time limit, pre-emption, scancel) gets SIGTERM: its running points
# write a checkpoint and release their claims. One killed outright leaves its claims behind;
# they are stale at once to a task on the same node (the pid is gone) and after 5 min without a
# heartbeat to one elsewhere, which then takes them over, as does a later submission.
# Re-submitting finishes what is left; finished points are never run again.
#
# RESULTS must be on a file system every node sees (the claims rely on atomic create and
# rename, which NFS ≥ 3 and Lustre/GPFS give).
#
# The binary: $VESPHASE if set (submit.sh sets it to an absolute path), else `vesphase` on
# PATH, else target/release/vesphase under the folder the job was submitted from.
#
# Each option below can be overridden on the sbatch command line (submit.sh passes its extra
# arguments there).
#
# Tasks: how many sweep processes run at once, at most (more than the points is pointless).
#SBATCH --array=0-3
# CPUs per task: the points one task runs at once (one core each, single-threaded solver).
#SBATCH --cpus-per-task=4
# Memory: the dense 3N × 3N system of a point is 0.3 MB at N = 64, 75 MB at N = 1024; a site's
# default per CPU is usually plenty. Remove one '#' to ask for memory explicitly.
##SBATCH --mem-per-cpu=500M
# Wall time per task. A task cut off by it checkpoints its points; resubmit to go on.
#SBATCH --time=04:00:00
#SBATCH --job-name=vesphase-sweep
# %A is the array's job id, %a the task index.
#SBATCH --output=vesphase-sweep-%A_%a.out

set -euo pipefail
if [[ $# -ne 2 ]]; then
    echo "usage: sbatch sweep-array.sbatch SPEC RESULTS" >&2
    exit 2
fi
spec=$1
results=$2
if [[ -z "${VESPHASE:-}" ]]; then
    if command -v vesphase >/dev/null; then
        VESPHASE=vesphase
    else
        VESPHASE=${SLURM_SUBMIT_DIR:-.}/target/release/vesphase
    fi
fi
echo "task ${SLURM_ARRAY_TASK_ID:-?} of array ${SLURM_ARRAY_JOB_ID:-?} on $(hostname):" \
    "$VESPHASE sweep $spec --results $results --jobs ${SLURM_CPUS_PER_TASK:-1}" >&2
# exec: the sweep itself is the job's process, so the scheduler's SIGTERM reaches it directly
# and it can checkpoint before the SIGKILL that follows KillWait seconds later.
exec "$VESPHASE" sweep "$spec" --results "$results" --jobs "${SLURM_CPUS_PER_TASK:-1}"
