#!/bin/bash
# One shard of a sweep (`mario-pca sweep run FILE --shard I/N`): a task of the job array
# scripts/slurm/submit sends. Resubmitted, it plays only the trials not yet saved.
source scripts/slurm/lib.sh
play_shard sweep run
