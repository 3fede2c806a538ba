#!/bin/bash
# The merge of a run's shards into RUN/merged, sent by scripts/slurm/submit to start once
# the shards have ended, however they ended. `mario-pca ... merge` refuses while trials
# are missing, listing them; this says which shards to resubmit, and how.
source scripts/slurm/lib.sh
case $KIND in
    experiment) merge=(experiment merge) ;;
    sweep) merge=(sweep merge) ;;
esac
dirs=() unfinished=()
for ((i = 0; i < SHARDS; i++)); do
    if [[ -e $RUN_DIR/shard-$i ]]; then dirs+=("$RUN_DIR/shard-$i"); fi
    if [[ ! -e $RUN_DIR/logs/shard-$i.done ]]; then unfinished+=("$i"); fi
done
if ((${#dirs[@]})) && "$MARIO_PCA" "${merge[@]}" "${dirs[@]}" --out "$RUN_DIR/merged"; then
    exit 0
fi
if ((${#unfinished[@]})); then
    echo "not merged: shards ${unfinished[*]} of $SHARDS did not finish (failed, cancelled or out of time)" >&2
    echo "resubmit them (each resumes from its saved trials), with a new merge after them:" >&2
    echo "  scripts/slurm/submit $MARIO_PCA_RUN --only $(IFS=,; echo "${unfinished[*]}")" >&2
fi
exit 1
