# Sourced by the job scripts. They run in the checkout (submit passes --chdir), with
# MARIO_PCA_RUN naming the run's copy of its workload and MARIO_PCA the binary.
set -euo pipefail
: "${MARIO_PCA_RUN:?submit this job with scripts/slurm/submit, which sets MARIO_PCA_RUN}"
# shellcheck source=paper.run
source "$MARIO_PCA_RUN"
RUN_DIR=$(dirname "$MARIO_PCA_RUN")
MARIO_PCA=${MARIO_PCA:-$PWD/target/release/mario-pca}

# Play this array task's shard with `$@` (the subcommand), into RUN/shard-I; mark the
# shard done once its every trial is saved.
play_shard() {
    : "${SLURM_ARRAY_TASK_ID:?not an array task: submit with scripts/slurm/submit}"
    local i=$SLURM_ARRAY_TASK_ID
    rm -f "$RUN_DIR/logs/shard-$i.done"
    "$MARIO_PCA" "$@" "${OPTIONS[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" \
        --shard "$i/$SHARDS" --out "$RUN_DIR/shard-$i" &
    local pid=$! status=0
    # On SIGTERM (scancel, the time limit) the shard records its sitting and exits. The
    # script waits for that: once it ends, Slurm kills what is left of the job at once.
    trap 'kill -TERM "$pid" 2>/dev/null' TERM
    wait "$pid" || status=$?
    if kill -0 "$pid" 2>/dev/null; then
        status=0
        wait "$pid" || status=$?
    fi
    trap - TERM
    ((status == 0)) || return "$status"
    touch "$RUN_DIR/logs/shard-$i.done"
}
