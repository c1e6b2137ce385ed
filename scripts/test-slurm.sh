#!/usr/bin/env bash
# A sweep as a Slurm job array, tested against a real Slurm on this machine (needs root).
#
# Installs Debian's slurm-wlm and munge unless present, starts a private one-node cluster on
# localhost (its own munged socket, ports, state and spool under a temporary folder: nothing of
# a system Slurm or munge is used or touched), then:
#   1. runs a tiny 4-point sweep plainly with `vesphase sweep` into a reference folder;
#   2. submits it with scripts/slurm/submit.sh as a 3-task array on a second folder (two tasks
#      run at once on the 2-CPU node), and while a task holds a claim on a half-run point,
#      scancels that task: the sweep gets SIGTERM, checkpoints and releases its claim, and the
#      pending task takes the point over at once;
#   3. then kills the rest of the array outright (SIGKILL to every sweep process: a KillWait
#      expired, the OOM killer), which leaves claims whose pids are gone, and checks that
#      `vesphase status` flags them stale;
#   4. re-submits the same command, which takes the stale claims over and finishes the sweep;
#   5. asserts summary.csv and every point's trajectory and shapes are byte-identical to the
#      plain run's, no claim is left, and the dependent plot job wrote the same figure;
#   6. runs tests/many_processes.rs's 2,000 trivial points as an 8-task array, all running at
#      once (--oversubscribe), and asserts each point ran once and summary.csv and boundary.csv
#      equal a plain run's.
# Every daemon it started is stopped on exit; every wait and every long command has a time limit
# within SLURM_TEST_BUDGET seconds (default 480), past which the script fails (non-zero).
# VESPHASE=path uses that binary instead of target/release/vesphase (built if out of date).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
budget=${SLURM_TEST_BUDGET:-480}
t0=$SECONDS

# Seconds left of the budget: the time limit of every long command (install, build, sweep).
left() { echo $((budget - (SECONDS - t0) > 1 ? budget - (SECONDS - t0) : 1)); }
say() { printf '[test-slurm %4ds] %s\n' "$((SECONDS - t0))" "$*"; }
fail() {
    say "FAIL: $*"
    exit 1
}

# --- the private cluster's folder and the cleanup of whatever this script started ----------
tmp=$(mktemp -d /tmp/vesphase-slurm.XXXXXX)
chmod 755 "$tmp"
munged_pid='' ctld_pid='' slurmd_pid='' ok=0

stop_pid() { # stop_pid PID NAME: SIGTERM, up to 10 s, then SIGKILL
    local pid=$1 name=$2
    [[ -n $pid ]] && kill -0 "$pid" 2>/dev/null || return 0
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do
        kill -0 "$pid" 2>/dev/null || {
            say "stopped $name (pid $pid)"
            return 0
        }
        sleep 0.1
    done
    kill -KILL "$pid" 2>/dev/null || true
    say "killed $name (pid $pid)"
}

# Processes whose environment names this run's slurm.conf and a job id: what the daemons
# started (job steps and the sweeps in them). Matched by that, never by a process name; read
# with bash builtins only, so no helper process of this script is seen.
our_job_pids() {
    local e pid v conf job
    for e in /proc/[0-9]*/environ; do
        pid=${e#/proc/}
        pid=${pid%/environ}
        [[ $pid == "$$" || $pid == "$BASHPID" ]] && continue
        conf='' job=''
        {
            while IFS= read -r -d '' v; do
                [[ $v == "SLURM_CONF=$tmp/slurm.conf" ]] && conf=1
                [[ $v == SLURM_JOB_ID=* ]] && job=1
            done <"$e"
        } 2>/dev/null || true
        [[ -n $conf && -n $job ]] && echo "$pid"
    done
}

cleanup() {
    local rc=$? pid
    trap - EXIT INT TERM
    set +e
    if [[ -n $ctld_pid ]] && kill -0 "$ctld_pid" 2>/dev/null; then
        timeout 10 scancel --quiet --user="$(id -un)" 2>/dev/null
        for _ in $(seq 50); do
            [[ -z $(timeout 5 squeue -h -o %i 2>/dev/null) ]] && break
            sleep 0.2
        done
    fi
    stop_pid "$slurmd_pid" slurmd
    stop_pid "$ctld_pid" slurmctld
    for pid in $(our_job_pids); do
        say "killing left-over job process $pid: $(tr '\0' ' ' </proc/"$pid"/cmdline 2>/dev/null)"
        kill -KILL "$pid" 2>/dev/null
    done
    stop_pid "$munged_pid" munged
    if [[ $ok == 1 ]]; then
        rm -rf "$tmp"
    else
        for f in "$tmp"/log/*.log; do
            [[ -f $f ]] || continue
            echo "----- last lines of $f"
            tail -n 25 "$f"
        done
        echo "----- kept for inspection: $tmp"
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# wait_until SECONDS WHAT COMMAND...: polls COMMAND every 0.25 s; fails after SECONDS or past
# the script's budget.
wait_until() {
    local limit=$1 what=$2 start=$SECONDS
    shift 2
    until "$@"; do
        if ((SECONDS - start > limit)); then
            fail "timed out after ${limit} s waiting for: $what"
        fi
        if ((SECONDS - t0 > budget)); then
            fail "over the script's budget of $budget s waiting for: $what"
        fi
        sleep 0.25
    done
}

# --- 1. Slurm and munge -----------------------------------------------------------------------
versions() { dpkg-query -W -f '${Package} ${Version}  ' slurm-wlm munge 2>/dev/null || true; }
if command -v slurmctld >/dev/null && command -v slurmd >/dev/null &&
    command -v sbatch >/dev/null && command -v munged >/dev/null; then
    say "slurm and munge already installed: $(versions)"
else
    say "installing slurm-wlm and munge (apt-get)"
    # Keep the packages' own services from starting: this script runs its own daemons.
    made_policy=0
    if [[ ! -e /usr/sbin/policy-rc.d ]]; then
        printf '#!/bin/sh\nexit 101\n' >/usr/sbin/policy-rc.d
        chmod 755 /usr/sbin/policy-rc.d
        made_policy=1
    fi
    install() {
        DEBIAN_FRONTEND=noninteractive timeout "$(left)" apt-get install -y -q --no-install-recommends \
            slurm-wlm munge >"$tmp/apt.log" 2>&1
    }
    if ! install; then
        say "apt-get install failed; apt-get update and retry"
        timeout "$(left)" apt-get update -q >>"$tmp/apt.log" 2>&1 || true
        install || {
            [[ $made_policy == 1 ]] && rm -f /usr/sbin/policy-rc.d
            tail -n 30 "$tmp/apt.log"
            fail "apt-get install slurm-wlm munge"
        }
    fi
    [[ $made_policy == 1 ]] && rm -f /usr/sbin/policy-rc.d
    say "installed $(versions)"
fi

# --- 2. the vesphase binary -------------------------------------------------------------------
if [[ -z "${VESPHASE:-}" ]]; then
    VESPHASE=$repo/target/release/vesphase
    # Reuse a binary newer than every source: CI's `cargo test --release` has just built it, and
    # a `cargo build` after it rebuilt the sweep crate here (half a minute).
    if [[ -x $VESPHASE && -z $(find crates Cargo.toml Cargo.lock -newer "$VESPHASE" -print -quit) ]]; then
        say "target/release/vesphase is newer than every source: using it"
    else
        say "building target/release/vesphase (cargo build --release)"
        timeout "$(left)" flock /tmp/vesphase-cargo.lock cargo build --release -q -p vesphase-cli --bin vesphase ||
            fail "cargo build"
    fi
fi
[[ -x $VESPHASE ]] || fail "$VESPHASE: not an executable"
VESPHASE=$(realpath "$VESPHASE")
export VESPHASE
say "vesphase: $VESPHASE"

# --- 3. a one-node cluster on localhost -------------------------------------------------------
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/jobs"
# munged wants its socket's folder searchable by all, and its key readable by it alone.
chmod 755 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munge_socket=$tmp/munge/munge.socket
say "starting munged (socket $munge_socket)"
munged --foreground --key-file="$tmp/munge/munge.key" --socket="$munge_socket" \
    --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
    --log-file="$tmp/log/munged.log" >>"$tmp/log/munged.stderr.log" 2>&1 &
munged_pid=$!
munge_ok() { timeout 5 munge -n -S "$munge_socket" 2>/dev/null | timeout 5 unmunge -S "$munge_socket" >/dev/null 2>&1; }
wait_until 20 "munged to answer" munge_ok

# The node as slurmd sees this machine (real CPUs, sockets, cores, memory).
node_line=$(timeout 20 slurmd -C | head -n 1)
node=$(sed -n 's/^NodeName=\([^ ]*\).*/\1/p' <<<"$node_line")
[[ -n $node ]] || fail "slurmd -C printed no NodeName: $node_line"
cat >"$tmp/slurm.conf" <<EOF
# One-node test cluster written by scripts/test-slurm.sh.
ClusterName=vesphase-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
# No cgroups: containers usually lack a writable cgroup tree.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MailProg=/bin/true
# Seconds between the SIGTERM of a cancelled or timed-out job and its SIGKILL.
KillWait=10
MinJobAge=600
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
# OverSubscribe=YES:4: jobs that ask (--oversubscribe) may share a core, up to 4 to a core, so the
# 8-task array of part 6 runs all at once on 2 CPUs; the others keep a core each.
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES:4
EOF
export SLURM_CONF=$tmp/slurm.conf
say "starting slurmctld and slurmd for node $node (${node_line#NodeName="$node" })"
slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/log/slurmctld.stderr.log" 2>&1 &
ctld_pid=$!
slurmd -D -f "$SLURM_CONF" >>"$tmp/log/slurmd.stderr.log" 2>&1 &
slurmd_pid=$!
node_idle() {
    kill -0 "$ctld_pid" 2>/dev/null || fail "slurmctld exited"
    kill -0 "$slurmd_pid" 2>/dev/null || fail "slurmd exited"
    [[ $(timeout 5 sinfo -h -n "$node" -o %t 2>/dev/null) == idle ]]
}
wait_until 60 "node $node to be idle" node_idle
say "cluster up: $(timeout 5 sinfo -h -o '%P %a %D %t %c CPUs %m MB')"

# --- 4. the sweep: 4 points of a few seconds each ---------------------------------------------
spec=$tmp/tiny.json
cat >"$spec" <<'EOF'
{ "name": "slurm-tiny",
  "base": { "flow": {"kind": "shear"}, "vesicle": {"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45},
    "duration": 160, "resolution": {"points": 24, "dt": 0.002, "order": 2}, "output": {"every": 100} },
  "capillary": [1, 2], "viscosity_ratio": [1, 5], "checkpoint_every": 2000, "early_stop": false }
EOF
name=slurm-tiny
points=4
ref=$tmp/reference
res=$tmp/cluster
sweep_dir=$res/$name

say "reference: $VESPHASE sweep $spec --results $ref --jobs 2"
start=$SECONDS
timeout "$(left)" "$VESPHASE" sweep "$spec" --results "$ref" --jobs 2 2>"$tmp/log/reference.log" ||
    fail "reference sweep: $(tail -n 3 "$tmp/log/reference.log")"
say "reference done in $((SECONDS - start)) s: $(tail -n 1 "$tmp/log/reference.log")"

# Job ids from submit.sh's "array job <id>: ..." and "plot job <id>: ..." lines.
submit() {
    local out
    out=$(cd "$tmp/jobs" && timeout 30 "$repo/scripts/slurm/submit.sh" "$spec" "$res" 3 \
        --cpus-per-task=1 --time=00:10:00) || fail "submit.sh: $out"
    echo "$out" | sed 's/^/    /' >&2
    array_job=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$out")
    plot_job=$(sed -n 's/^plot job \([0-9]*\):.*/\1/p' <<<"$out")
    [[ -n $array_job && -n $plot_job ]] || fail "no job ids in: $out"
}
plot_state() { timeout 10 scontrol -o show job "$1" | grep -oE '(JobState|ExitCode)=[^ ]*' | tr '\n' ' '; }
jobs_gone() { # no job of the given ids is pending, running or completing
    local left
    left=$(timeout 5 squeue -h -j "$1" -o %i 2>/dev/null) || return 1
    [[ -z $left ]]
}
task_states() { # JobId=… JobState=… ExitCode=… of every job whose id or array id is $1
    timeout 10 scontrol -o show job "$1" |
        sed -n 's/.*JobId=\([0-9]*\) ArrayJobId=[0-9]* ArrayTaskId=\([0-9]*\).*JobState=\([A-Z_]*\).*ExitCode=\([0-9:]*\).*/task \2 (job \1): \3, exit \4/p'
}

checkpoint_step() { grep -oE '"step": *[0-9]+' "$1/checkpoint.json" | head -n 1 | grep -oE '[0-9]+$'; }
total_steps=80000 # duration / dt

# Claims that a live sweep of array $1 holds on a point that is checkpointed, unfinished and at
# most half-way, one "point-folder pid job task step" line each (the sweep is the job's own
# process, the sbatch file execs it, so its environment names its job and task).
live_claims() {
    local claim dir pid env step
    for claim in "$sweep_dir"/points/*/claim.json; do
        [[ -f $claim ]] || continue
        dir=${claim%/claim.json}
        [[ -f $dir/checkpoint.json && ! -f $dir/summary.json ]] || continue
        step=$(checkpoint_step "$dir") || continue
        ((step <= total_steps / 2)) || continue
        pid=$(sed -n 's/.*"pid":\([0-9]*\).*/\1/p' "$claim")
        [[ -n $pid ]] || continue
        env=$(tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null) || continue
        grep -qx "SLURM_ARRAY_JOB_ID=$1" <<<"$env" || continue
        echo "$dir $pid $(sed -n 's/^SLURM_JOB_ID=//p' <<<"$env") $(sed -n 's/^SLURM_ARRAY_TASK_ID=//p' <<<"$env") $step"
    done
}
# The sweep processes of array $1: the vesphase binary with the array's id in its environment.
array_sweep_pids() {
    local e pid v
    for e in /proc/[0-9]*/environ; do
        pid=${e#/proc/}
        pid=${pid%/environ}
        [[ $(readlink "/proc/$pid/exe" 2>/dev/null) == "$VESPHASE" ]] || continue
        {
            while IFS= read -r -d '' v; do
                [[ $v == "SLURM_ARRAY_JOB_ID=$1" ]] && echo -n "$pid "
            done <"$e"
        } 2>/dev/null || true
    done
}
has_live_claim() { [[ -n $(live_claims "$1") ]]; }
claim_pid() { sed -n 's/.*"pid":\([0-9]*\).*/\1/p' "$1/claim.json" 2>/dev/null; }
show_status() {
    say "vesphase status $sweep_dir:"
    "$VESPHASE" status "$sweep_dir" | tee "$tmp/status.txt" | sed 's/^/    /'
}
task_log() { echo "$tmp/jobs/vesphase-sweep-$1_$2.out"; }

say "submitting the 3-task array (2 run at once on 2 CPUs): scripts/slurm/submit.sh $spec $res 3 --cpus-per-task=1 --time=00:10:00"
submit
first_array=$array_job first_plot=$plot_job

# 4a. scancel one task while it holds a claim on a half-run point: the scheduler's SIGTERM.
wait_until 90 "a task of array $first_array to hold a claim on a checkpointed point" has_live_claim "$first_array"
read -r point victim_pid victim_job victim_task step <<<"$(live_claims "$first_array" | head -n 1)"
say "task $victim_task (job $victim_job, pid $victim_pid) holds point ${point##*/}, checkpointed at step $step of $total_steps"
show_status
say "scancel ${first_array}_$victim_task"
timeout 10 scancel "${first_array}_$victim_task" || fail "scancel"
pid_gone() { ! kill -0 "$1" 2>/dev/null; }
wait_until 30 "the cancelled task's sweep (pid $victim_pid) to end" pid_gone "$victim_pid"
# The sweep handles SIGTERM: the point writes a checkpoint and its claim is released, so
# another task (the pending one, on the freed CPU) can resume it at once.
now_pid=$(claim_pid "$point")
if [[ $now_pid == "$victim_pid" ]]; then
    fail "the cancelled task left its claim on ${point##*/} (pid $victim_pid): it did not stop cleanly on SIGTERM"
fi
say "after scancel: the task's claim is gone (claim.json now: $([[ -n $now_pid ]] && echo "held by pid $now_pid" || echo none));" \
    "checkpoint at step $(checkpoint_step "$point" || echo -), summary.json: $([[ -f $point/summary.json ]] && echo yes || echo no)"
grep -q 'interrupted; run the same command again to resume' "$(task_log "$first_array" "$victim_task")" ||
    fail "the cancelled task did not stop as interrupted: $(cat "$(task_log "$first_array" "$victim_task")")"
say "cancelled task's log ends: $(tail -n 1 "$(task_log "$first_array" "$victim_task")")"

# 4b. Then the rest of the array dies outright (SIGKILL, as when the KillWait after a SIGTERM
# expires, or the OOM killer strikes): the claims stay behind with their pids gone, for the
# re-submission to take over.
none_pending() { [[ -z $(timeout 5 squeue -h -j "$1" -t PD -o %i 2>/dev/null) ]]; }
wait_until 30 "every task of array $first_array to have started" none_pending "$first_array"
wait_until 90 "a live claim of array $first_array on a checkpointed point" has_live_claim "$first_array"
live_claims "$first_array" >"$tmp/killed-claims.txt"
while read -r p pid job task step; do
    say "task $task (job $job, pid $pid) holds point ${p##*/} at step $step"
done <"$tmp/killed-claims.txt"
# Every sweep process of the array, not just those in the list: a survivor would take the
# claims over at once. (scancel --signal=KILL is no such kill: Slurm makes it a cancel, SIGTERM
# first.)
victims=$(array_sweep_pids "$first_array")
say "kill -KILL $victims(the sweeps of every running task)"
for pid in $victims; do
    kill -KILL "$pid"
done
for pid in $victims; do
    wait_until 30 "pid $pid to die" pid_gone "$pid"
done
while read -r p pid job task step; do
    wait_until 30 "pid $pid to die" pid_gone "$pid"
    [[ $(claim_pid "$p") == "$pid" ]] || fail "point ${p##*/}: the killed task's claim (pid $pid) is not there"
done <"$tmp/killed-claims.txt"
say "after the SIGKILL: $(wc -l <"$tmp/killed-claims.txt") claim(s) left behind by dead pids"
wait_until 120 "array $first_array and plot job $first_plot to end" jobs_gone "$first_array,$first_plot"
say "first submission ended:"
task_states "$first_array" | sed 's/^/    /'
say "    plot job $first_plot: $(plot_state "$first_plot")"
show_status
stale=$(sed -n 's/^total: .*running (\([0-9]*\) stale).*/\1/p' "$tmp/status.txt")
((stale >= $(wc -l <"$tmp/killed-claims.txt"))) ||
    fail "status flags $stale stale claims, expected at least $(wc -l <"$tmp/killed-claims.txt")"
grep -q "STALE (pid .* is gone on this host)" "$tmp/status.txt" || fail "status does not flag the dead claims"
done_before=$(sed -n 's/^  done  *\([0-9]*\).*/\1/p' "$tmp/status.txt")

# 4c. Re-submit the same command: it takes over the stale claims and finishes what is left.
say "re-submitting the same command"
submit
wait_until 240 "array $array_job and plot job $plot_job to end" jobs_gone "$array_job,$plot_job"
say "re-submission ended:"
task_states "$array_job" | sed 's/^/    /'
second_ran=0
for t in 0 1 2; do
    r=$(sed -n 's/^sweep: .*, \([0-9]*\) run now.*/\1/p' "$(task_log "$array_job" "$t")" | tail -n 1)
    second_ran=$((second_ran + ${r:-0}))
done
# Every task of the re-submission ends normally, so its counts are complete: the points left
# unfinished by the first submission, each run to its end exactly once.
((second_ran == points - done_before)) ||
    fail "the re-submission ran $second_ran point(s) to the end; $((points - done_before)) were left"
say "the re-submission ran the $second_ran point(s) left to the end, each once"

# --- 5. checks --------------------------------------------------------------------------------
show_status
grep -qxF "total: $points points: $points done, 0 running (0 stale), 0 failed, 0 pending" "$tmp/status.txt" ||
    fail "status does not report every point done"
for d in "$sweep_dir"/points/*/; do
    [[ -f $d/summary.json ]] || fail "point ${d%/}: no summary.json"
    [[ ! -e $d/claim.json ]] || fail "point ${d%/}: claim.json left behind"
done
# Each point ran to its end once over all tasks of both submissions. Every sweep that was not
# killed outright ends its log with "sweep: 4 points, A already done, R run now, F failed"
# (a SIGTERM'd one too, before its "interrupted" line).
ran=0 silent=0
for log in "$tmp"/jobs/vesphase-sweep-*.out; do
    line=$(grep -E '^sweep: [0-9]+ points, ' "$log" | tail -n 1) || true
    say "    ${log##*/}: ${line:-(no final line: killed)}"
    [[ -n $line ]] || silent=1
    r=$(sed -n 's/.*, \([0-9]*\) run now.*/\1/p' <<<"$line")
    ran=$((ran + ${r:-0}))
done
if [[ $silent == 0 ]]; then
    ((ran == points)) || fail "points run to the end: $ran over all tasks, expected $points"
else
    ((ran <= points)) || fail "points run to the end: $ran over all tasks, more than $points"
fi
for d in "$ref/$name"/points/*/; do
    key=$(basename "$d")
    for f in trajectory.csv shapes.csv; do
        cmp -s "$d/$f" "$sweep_dir/points/$key/$f" || fail "point $key: $f differs from the plain run's"
    done
done
say "every point's trajectory.csv and shapes.csv are byte-identical to the plain run's"
cmp "$ref/$name/summary.csv" "$sweep_dir/summary.csv" ||
    fail "summary.csv of the cluster run differs from the plain run's"
say "summary.csv is byte-identical to the plain run's ($(wc -l <"$sweep_dir/summary.csv") lines)"
plot_log=$tmp/jobs/vesphase-plot-$plot_job.out
grep -q "wrote $sweep_dir/phase-diagram.svg" "$plot_log" ||
    fail "the plot job did not write the figure: $(cat "$plot_log")"
timeout 10 scontrol -o show job "$plot_job" | grep -q 'JobState=COMPLETED' || fail "plot job not COMPLETED"
cmp "$ref/$name/phase-diagram.svg" "$sweep_dir/phase-diagram.svg" ||
    fail "phase-diagram.svg differs from the plain run's"
say "the plot job (afterany:$array_job) wrote $sweep_dir/phase-diagram.svg, identical to the plain run's"
# --- 6. eight tasks at once on 2,000 trivial points (tests/many_processes.rs's sweep) ---------
# The claims and each process's own tables (written from its ledger of verified points, whole,
# renamed into place) under an 8-task array: every point run once, the tables equal to one
# process's.
many=$tmp/many.json
cat >"$many" <<'EOF'
{ "name": "slurm-many",
  "base": { "flow": {"kind": "taylor_green", "vortex_size": 18},
    "vesicle": {"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90},
    "duration": 0.2, "resolution": {"points": 16, "dt": 0.01, "order": 2}, "output": {"every": 10} },
  "capillary": {"min": 0.1, "max": 10, "count": 50}, "viscosity_ratio": {"min": 1, "max": 10, "count": 40},
  "extend_up_to": 1, "checkpoint_every": 1000 }
EOF
many_points=2000
say "reference: $VESPHASE sweep $many --results $tmp/many-reference --jobs 2"
start=$SECONDS
timeout "$(left)" "$VESPHASE" sweep "$many" --results "$tmp/many-reference" --jobs 2 2>"$tmp/log/many-reference.log" ||
    fail "reference sweep: $(tail -n 3 "$tmp/log/many-reference.log")"
say "reference done in $((SECONDS - start)) s: $(tail -n 1 "$tmp/log/many-reference.log")"
out=$(cd "$tmp/jobs" && timeout 30 "$repo/scripts/slurm/submit.sh" "$many" "$tmp/many-cluster" 8 \
    --cpus-per-task=1 --oversubscribe --time=00:20:00) || fail "submit.sh: $out"
echo "$out" | sed 's/^/    /'
many_array=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$out")
many_plot=$(sed -n 's/^plot job \([0-9]*\):.*/\1/p' <<<"$out")
[[ -n $many_array && -n $many_plot ]] || fail "no job ids in: $out"
running_at_once=0
# Also keeps the largest number of the array's tasks seen running at once.
many_done() {
    local n
    n=$(timeout 5 squeue -h -j "$many_array" -t R -o %i 2>/dev/null | wc -l) || return 1
    ((n > running_at_once)) && running_at_once=$n
    jobs_gone "$many_array,$many_plot"
}
start=$SECONDS
wait_until 600 "array $many_array and plot job $many_plot to end" many_done
say "8-task array ended in $((SECONDS - start)) s, at most $running_at_once task(s) seen running at once:"
task_states "$many_array" | sed 's/^/    /'
((running_at_once >= 4)) || fail "at most $running_at_once tasks ran at once: not a concurrent test"
many_ran=0
for t in $(seq 0 7); do
    log=$(task_log "$many_array" "$t")
    line=$(grep -E '^sweep: [0-9]+ points, ' "$log" | tail -n 1) || fail "task $t: no final line: $(tail -n 3 "$log")"
    say "    task $t: $line"
    r=$(sed -n 's/.*, \([0-9]*\) run now.*/\1/p' <<<"$line")
    many_ran=$((many_ran + r))
done
((many_ran == many_points)) || fail "points run to the end: $many_ran over the 8 tasks, expected $many_points"
for f in summary.csv boundary.csv; do
    cmp "$tmp/many-reference/slurm-many/$f" "$tmp/many-cluster/slurm-many/$f" ||
        fail "$f of the 8-task array differs from the plain run's"
done
[[ -z $(find "$tmp/many-cluster/slurm-many/points" -name claim.json -print -quit) ]] || fail "a claim was left behind"
say "8 tasks ran the $many_points points once each; summary.csv and boundary.csv are byte-identical to the plain run's"

ok=1
say "PASS in $((SECONDS - t0)) s"
