#!/usr/bin/env bash
# dofgraph dataset split into shards under GNU parallel writes what one unsharded run writes,
# byte for byte; a run that finds samples written renders only the rest (an interrupted one
# resumes). Usage: dataset_shards.sh DOFGRAPH SPEC SCRATCH
set -euo pipefail
dofgraph=$1 spec=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
"$dofgraph" dataset "$spec" --out-dir "$scratch/whole" > "$scratch/whole.log"
# --halt now,fail=1: a shard that fails fails the run.
parallel --halt now,fail=1 "$dofgraph" dataset "$spec" --out-dir "$scratch/sharded" --shard {}/3 \
  ::: 0 1 2 > "$scratch/sharded.log"
diff -r "$scratch/whole" "$scratch/sharded"
count=$(find "$scratch/whole" -name image.exr | wc -l)
[ "$count" -gt 3 ] || { echo "expected more than 3 samples, got $count"; exit 1; }
# Resume: one sample gone, shard 1 of 3 renders it alone.
gone=$(cd "$scratch/sharded" && ls -d *_00001)
rm -r "$scratch/sharded/$gone"
"$dofgraph" dataset "$spec" --out-dir "$scratch/sharded" --shard 1/3 > "$scratch/resume.log"
grep -q "already written" "$scratch/resume.log"
[ "$(grep -c '^\[' "$scratch/resume.log")" = 1 ] || { cat "$scratch/resume.log"; exit 1; }
grep -q "\] $gone " "$scratch/resume.log" || { cat "$scratch/resume.log"; exit 1; }
diff -r "$scratch/whole" "$scratch/sharded"
echo "shards: $count samples, the same bytes sharded, resumed and whole"
