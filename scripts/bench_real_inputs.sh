#!/usr/bin/env bash
# Real inputs at real sizes, on this machine, in one run: the whole-process wall time and peak
# memory of sgsoft_match, each beside PCL FPFH matching of the same pair (build/bench/match_fpfh,
# same loading, radius tuned on the benchmark training split), on
#   - a 5k FAUST_r pair (tr_reg_080 -> tr_reg_081), and --pairs over 20 pairs of 20 FAUST_r shapes;
#   - one 5k shape described to a descriptor file (sgsoft_describe, five runs: the median);
#   - a ~100k-vertex pair of generated MakeHuman bodies (sgsoft_synth --remesh 0.004) and the same
#     two bodies at ~5k vertices (--remesh 0.0168);
#   - a 1M-point cloud pair of the same bodies (--points 1000000) and the same as 5k-point clouds;
# with the mean geodesic error at full resolution from sgsoft_synth's ground truth (--gt-sample:
# evenly spaced points, one geodesic solve each), the split that sgsoft_match prints, and the
# recall of the coarse-to-fine search against exact search (build/bench/lifted_recall).
#   scripts/bench_real_inputs.sh [DATA] [WORK]   (defaults ../shared/data, build/bench_real_inputs)
# The generated shapes are cached in WORK; a summary table is printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
work=${2:-build/bench_real_inputs}
bin=build/apps
bench=build/bench
mkdir -p "$work"
summary="$work/summary.txt"
: > "$summary"
log() { echo "$*" | tee -a "$summary"; }
log "real-inputs benchmark, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load before: $(cut -d' ' -f1-3 /proc/loadavg)"

generate() { # name, sgsoft_synth options...
  local name=$1; shift
  if [ ! -f "$work/$name/human_0001.vts" ]; then
    rm -rf "${work:?}/$name"
    $bin/sgsoft_synth --out "$work/$name" --count 2 --seed 7 --variety narrow --vts "$@" | tail -1
  fi
}
generate fine --remesh 0.004
generate coarse --remesh 0.0168
generate cloud --remesh 0.004 --points 1000000
generate cloud5k --remesh 0.004 --points 5000

limit=900 # seconds any one process may take; PCL FPFH at full resolution gets $fpfh_limit
fpfh_limit=${FPFH_LIMIT:-300}
timed() { # label, command...: "seconds peak-MB" of the whole process (stdout kept in LABEL.log)
  local label=$1; shift
  if /usr/bin/time -f "%e %M" -o "$work/$label.time" timeout "$limit" "$@" > "$work/$label.log" 2>&1; then
    awk '{ printf "%.2f s, %.0f MB", $1, $2 / 1024 }' "$work/$label.time"
  else
    echo "stopped after $limit s"
    echo "$limit 0" > "$work/$label.time"
  fi
}
timed_fpfh() { local saved=$limit; limit=$fpfh_limit; timed "$@"; limit=$saved; }
error_of() { grep -o 'mean geodesic error x100: [0-9.]*' "$work/$1.log" | awk '{ print $5 }'; }
split_of() { grep '^time:' "$work/$1.log" | sed 's/^time: //'; }

faust=$data/FAUST_r/vtx_5k
pair_5k="$faust/tr_reg_080.off $faust/tr_reg_081.off"
log ""
log "| input | sgsoft_match | PCL FPFH matching | ratio |"
log "|---|---|---|---|"
row() { # label, sgsoft label, fpfh label
  local s f
  s=$(awk '{ print $1 }' "$work/$2.time" 2>/dev/null || echo nan)
  f=$(awk '{ print $1 }' "$work/$3.time" 2>/dev/null || echo nan)
  local ratio
  ratio=$(awk -v s="$s" -v f="$f" 'BEGIN { if (f > 0) printf "%.2fx", s / f; else print "n/a" }')
  case "$5" in stopped*) ratio="below $(awk -v s="$s" -v f="$f" 'BEGIN { printf "%.2fx", s / f }')" ;; esac
  log "| $1 | $4 | $5 | $ratio |"
}
help=$(timed help $bin/sgsoft_match --help)
m5=$(timed match_5k $bin/sgsoft_match $pair_5k --map "$work/5k.map")
f5=$(timed fpfh_5k $bench/match_fpfh $pair_5k --map "$work/5k_fpfh.map")
row "5k FAUST_r pair" match_5k fpfh_5k "$m5" "$f5"

# --pairs over 20 pairs of 20 training shapes (each described once).
: > "$work/pairs.txt"
for i in $(seq 0 19); do
  printf '%s %s %s\n' "$faust/tr_reg_$(printf %03d "$i").off" "$faust/tr_reg_$(printf %03d $(( (i + 1) % 20 ))).off" \
    "$work/pairs_$i.map" >> "$work/pairs.txt"
done
mp=$(timed match_pairs $bin/sgsoft_match --pairs "$work/pairs.txt")
# A 5k description takes a quarter of a second, where the machine's minute-to-minute noise shows:
# five runs, their median with the fastest and slowest.
for r in 1 2 3 4 5; do
  timed describe_5k_$r $bin/sgsoft_describe "$faust/tr_reg_080.off" -o "$work/tr_reg_080.sgdesc" > /dev/null
done
describe=$(cat "$work"/describe_5k_[1-5].time | sort -n | awk '{ s[NR] = $1; m[NR] = $2 }
  END { printf "median %.2f s (fastest %.2f, slowest %.2f, 5 runs), %.0f MB", s[3], s[1], s[5], m[3] / 1024 }')

fine="$work/fine/human_0000.off $work/fine/human_0001.off"
m100=$(timed match_100k $bin/sgsoft_match $fine --map "$work/100k.map")
f100=$(timed_fpfh fpfh_100k $bench/match_fpfh $fine --map "$work/100k_fpfh.map")
row "~100k-vertex pair ($(sed -n 2p "$work/fine/human_0000.off" | cut -d' ' -f1), $(sed -n 2p "$work/fine/human_0001.off" | cut -d' ' -f1))" \
  match_100k fpfh_100k "$m100" "$f100"
cloud="$work/cloud/human_0000.ply $work/cloud/human_0001.ply"
m1m=$(timed match_1m $bin/sgsoft_match $cloud --map "$work/1m.map")
f1m=$(timed_fpfh fpfh_1m $bench/match_fpfh $cloud --map "$work/1m_fpfh.map")
row "1M-point cloud pair" match_1m fpfh_1m "$m1m" "$f1m"
log ""
log "sgsoft_match --help: $help"
log "sgsoft_match --pairs, 20 pairs of 20 shapes: $mp ($(awk '{ printf "%.3f", $1 / 20 }' "$work/match_pairs.time") s per pair)"
log "sgsoft_describe of one 5k shape to a descriptor file: $describe"
log ""
log "split (sgsoft_match's own report):"
for l in match_5k match_100k match_1m; do log "  $l: $(split_of $l)"; done

# Accuracy at full resolution against the same bodies at ~5k (separate runs: evaluation is slow).
timed gt_coarse $bin/sgsoft_match $work/coarse/human_0000.off $work/coarse/human_0001.off \
  --gt "$work/coarse/human_0000.vts" "$work/coarse/human_0001.vts" > /dev/null
timed gt_fine $bin/sgsoft_match $fine --gt "$work/fine/human_0000.vts" "$work/fine/human_0001.vts" --gt-sample 1000 > /dev/null
timed gt_cloud5k $bin/sgsoft_match $work/cloud5k/human_0000.ply $work/cloud5k/human_0001.ply \
  --gt "$work/cloud5k/human_0000.vts" "$work/cloud5k/human_0001.vts" > /dev/null
timed gt_cloud $bin/sgsoft_match $cloud --gt "$work/cloud/human_0000.vts" "$work/cloud/human_0001.vts" --gt-sample 300 > /dev/null
log ""
log "mean geodesic error x100 (same two bodies):"
log "  meshes: ~5k vertices $(error_of gt_coarse) (all ground-truth points), ~100k vertices $(error_of gt_fine) (1000 points)"
log "  clouds: 5k points $(error_of gt_cloud5k) (all ground-truth points), 1M points $(error_of gt_cloud) (300 points)"

log ""
log "coarse-to-fine search of the raw map against exact search:"
$bench/lifted_recall $fine --samples 2000 | tee -a "$summary"
log ""
log "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
