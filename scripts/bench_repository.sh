#!/usr/bin/env bash
# Repository scale on this machine: generates COUNT MakeHuman bodies of about 5k vertices
# (sgsoft_synth), describes and maps them to the template with sgsoft_batch in one process and
# with two MPI ranks (checking that both give the same files), indexes every descriptor
# (sgsoft_index: exact and IVF), and measures, on bodies that are not in the repository, recall@1
# of the IVF index against exact search and the time per query of both.
#   scripts/bench_repository.sh [COUNT] [WORK]      (default 200 bodies, build/bench_repository)
# Prints one summary block at the end (the figures in docs/BENCHMARKS.md).
set -euo pipefail
cd "$(dirname "$0")/.."
count=${1:-200}
work=${2:-build/bench_repository}
bin=build/apps
mkdir -p "$work"
log() { echo "$*" | tee -a "$work/summary.txt"; }
: > "$work/summary.txt"
log "repository benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, load before: $(cut -d' ' -f1-3 /proc/loadavg)"

if [ "$(ls "$work"/bodies/*.off 2>/dev/null | wc -l)" -ne "$count" ]; then
  rm -rf "$work/bodies"
  $bin/sgsoft_synth --out "$work/bodies" --count "$count" --remesh 0.016 --seed 21 --variety narrow | tail -1
fi
if [ ! -f "$work/queries/human_0001.off" ]; then
  $bin/sgsoft_synth --out "$work/queries" --count 2 --remesh 0.016 --seed 999 --variety narrow | tail -1
fi
ls "$work"/bodies/*.off | sed "s#^$work/##" > "$work/manifest.txt"
template=examples/data/human_a.off

timed() { # label, command...: wall seconds and peak memory of one process tree
  local label=$1; shift
  local start=$(date +%s.%N)
  /usr/bin/time -f "%M" -o "$work/$label.mem" "$@" > "$work/$label.log" 2>&1
  local end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }'
}

rm -rf "$work/one" "$work/two"
t1=$(timed batch1 $bin/sgsoft_batch --manifest "$work/manifest.txt" --out "$work/one" --template $template --threads 2)
t2=$(timed batch2 env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 \
       $bin/sgsoft_batch --manifest "$work/manifest.txt" --out "$work/two" --template $template --threads 1)
same=yes
for f in "$work"/one/descriptors/*.sgdesc "$work"/one/maps/*.map; do
  cmp -s "$f" "${f/\/one\//\/two\/}" || same=no
done
rows=$(awk 'NR > 1 { s += $2 } END { print s }' "$work/one/report.tsv")
log "shapes: $count, descriptors: $rows"
log "batch, 1 process x 2 threads: $t1 s ($(awk -v n="$count" -v t="$t1" 'BEGIN { printf "%.1f", 60 * n / t }') shapes/min)"
log "batch, 2 MPI ranks x 1 thread: $t2 s ($(awk -v n="$count" -v t="$t2" 'BEGIN { printf "%.1f", 60 * n / t }') shapes/min); same outputs as 1 process: $same"

for kind in exact ivf; do
  /usr/bin/time -f "%e s, %M kB peak" -o "$work/index-$kind.time" \
    $bin/sgsoft_index build "$work/one" -o "$work/repo-$kind.index" --kind $kind > "$work/index-$kind.log"
  log "index $kind: $(cat "$work/index-$kind.log"); process: $(cat "$work/index-$kind.time")"
done
$bin/sgsoft_index evaluate "$work/repo-ivf.index" "$work/queries/human_0000.off" "$work/queries/human_0001.off" \
  --nprobe 4,8,16,32,64 > "$work/evaluate.log"
cat "$work/evaluate.log" | tee -a "$work/summary.txt"
/usr/bin/time -f "%e s" -o "$work/query.time" $bin/sgsoft_index query "$work/repo-ivf.index" "$work/queries/human_0000.off" \
  --template-coordinates --out "$work/query.tsv" 2> "$work/query.log"
log "query of a new shape, every vertex, with template coordinates: $(tail -1 "$work/query.log"); whole process $(cat "$work/query.time")"
log "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
