#!/usr/bin/env bash
# One step of the render farm, run by a Slurm job: runs the command it is given and turns
# Plume's exit status into the farm's decision.
#   0        done;
#   2        bad input (a malformed scene, a bad option): retrying cannot help, so the job
#            fails at once and the jobs that depend on it are cancelled;
#   anything else, 4 included (stopped by SIGTERM: pre-empted, or out of time): a fault
#            that another try may not meet (a node lost, a full disk), so the job is put
#            back in the queue, up to PLUME_FARM_RETRIES times (default 2).
# Usage (in a batch script): farm_task.sh COMMAND [ARGS...]
set -uo pipefail
retries=${PLUME_FARM_RETRIES:-2}
job=${SLURM_JOB_ID:?farm_task.sh runs inside a Slurm job}
if [ -n "${SLURM_ARRAY_JOB_ID:-}" ]; then job=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}; fi

status=0
"$@" || status=$?
case $status in
  0) exit 0 ;;
  2)
    echo "plume farm: job $job: bad input (status 2), not retried" >&2
    exit 2
    ;;
  *)
    tries=${SLURM_RESTART_COUNT:-0}
    if [ "$tries" -lt "$retries" ]; then
      echo "plume farm: job $job: status $status, requeued (retry $((tries + 1)) of $retries)" >&2
      scontrol requeue "$job"
    else
      echo "plume farm: job $job: status $status, no retries left" >&2
    fi
    exit "$status"
    ;;
esac
