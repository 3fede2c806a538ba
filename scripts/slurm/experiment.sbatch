#!/bin/bash
# One shard of an experiment (`mario-pca experiment --shard I/N`): a task of the job
# array scripts/slurm/submit sends. Resubmitted, it plays only the trials not yet saved.
source scripts/slurm/lib.sh
play_shard experiment
