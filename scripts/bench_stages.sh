#!/usr/bin/env bash
# The stages after the mesher, for one or more vdbmesh binaries side by side (never part of the
# tests): medians of N default runs (`mesh INPUT --iso 150 --profile`) per binary, input and
# thread count, of the split, relaxation and quality stages, their sum, the total and the peak
# RSS; and the bare run (`--relax 0 --no-quality --min-volume 0`, 2 threads) of each binary.
# Inputs: bench.sh's vertebra (256^3) and spine (512x512x1000), written as .nii by the first
# binary. Usage: scripts/bench_stages.sh [-n REPS] BINARY...   (default 5 repetitions)
set -euo pipefail
reps=5
if [ "${1:-}" = -n ]; then reps=$2; shift 2; fi
[ $# -ge 1 ] || { echo "usage: $0 [-n REPS] BINARY..." >&2; exit 2; }
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
"$1" phantom vertebra --dims 256,256,256 --noise 40 -o "$w/v256.nii" -q
"$1" phantom spine --dims 512,512,1000 --spacing 0.5,0.5,0.5 --noise 40 -o "$w/spine512.nii" -q
printf "%-24s %-9s %3s %-8s %7s %7s %7s %7s %7s %7s\n" binary input thr run split relax quality sum total rss
for bin in "$@"; do
  for input in v256 spine512; do
    for variant in default bare; do
      for t in 1 2; do
        [ "$variant" = bare ] && [ "$t" = 1 ] && continue
        extra=(); [ "$variant" = bare ] && extra=(--relax 0 --no-quality --min-volume 0)
        for ((r = 0; r < reps; r++)); do
          rm -f "$w/sb.vtu"  # a new file each run (bench.sh says why)
          "$bin" mesh "$w/$input.nii" --iso 150 --threads $t "${extra[@]}" -o "$w/sb.vtu" \
              --report "$w/sb$r.json" --profile -q >/dev/null
        done
        python3 - "$bin" $input $t $variant $reps "$w" <<'PY'
import json, sys, statistics as st
b, inp, t, var, reps, w = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5]), sys.argv[6]
rows = [json.load(open('%s/sb%d.json' % (w, r))) for r in range(reps)]
g = lambda k: st.median([r['timings_s'].get(k, 0.0) for r in rows])
s = st.median([sum(r['timings_s'].get(k, 0.0) for k in ('split', 'relax', 'quality')) for r in rows])
rss = st.median([r['peak_rss_mb'] for r in rows])
name = b[-24:]
print('%-24s %-9s %3s %-8s %7.3f %7.3f %7.3f %7.3f %7.3f %7.0f' % (name, inp, t, var, g('split'), g('relax'), g('quality'), s, g('total'), rss))
PY
      done
    done
  done
done
