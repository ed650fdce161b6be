#!/usr/bin/env bash
# Benchmarks (never part of the tests): the mesher alone with Google Benchmark, and the whole
# CLI run (read, mesh, write) with its wall time and peak RSS, by default and bare, beside VTK:
# the vertebra, the spine as NIfTI and MetaImage, a 300^3 trabecular core and (if present) the L3
# CT, each with its stages' shares and the improvement stages at 1 and 2 threads. Quote medians;
# machines are noisy. Usage: scripts/bench.sh [repetitions]   (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
bash scripts/setup.sh libvtk9-dev   # VTK only for the comparison below, never for vdbmesh
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DVDBMESH_BENCH=ON -DVDBMESH_BENCH_VTK=ON \
    -DVDBMESH_BUILD_TESTS=OFF >/dev/null
cmake --build build-bench -j "${VDBMESH_JOBS:-2}" --target vdbmesh vdbmesh_bench vtk_clip_pipeline

echo "== mesher alone (Google Benchmark, median of $reps) =="
# The CLI runs on huge pages through jemalloc (cli/allocator.cpp); the benchmark binary gets
# them from glibc's malloc here.
GLIBC_TUNABLES=glibc.malloc.hugetlb=1 build-bench/vdbmesh_bench --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_filter='.*' 2>/dev/null | grep -E "Benchmark|median"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build-bench/vdbmesh phantom vertebra --dims 256,256,256 --noise 40 -o "$work/vertebra256.nii.gz" -q
build-bench/vdbmesh phantom spine --dims 160,160,400 --noise 40 -o "$work/spine.nii.gz" -q

# One JSON field as a number.
field() { grep -o "\"$2\": *[0-9.e+-]*" "$1" | head -1 | sed 's/.*: *//'; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

# Every timed run writes a new file, as the I/O floor below does: rewriting a file that was just
# written makes ext4 start writing the old one back (auto_da_alloc, on rename and on truncate
# alike), which costs either pipeline 0.3 s of the vertebra's 0.2 GB and is not theirs.
echo "== whole run: vdbmesh mesh ... -o X.inp (median of $reps) =="
printf "%-22s %8s %10s %12s %14s %10s\n" input threads elements "wall s" "elements/s" "RSS MB"
for input in vertebra256 spine; do
    for threads in 1 2; do
        walls=(); rss=(); elements=0
        for ((r = 0; r < reps; r++)); do
            rm -f "$work/out.inp"
            build-bench/vdbmesh mesh "$work/$input.nii.gz" --iso 150 --threads "$threads" \
                -o "$work/out.inp" --report "$work/r.json" -q
            walls+=("$(field "$work/r.json" total)")
            rss+=("$(field "$work/r.json" peak_rss_mb)")
            elements=$(field "$work/r.json" elements)
        done
        wall=$(printf "%s\n" "${walls[@]}" | median)
        mem=$(printf "%s\n" "${rss[@]}" | median)
        printf "%-22s %8d %10d %12.3f %14.0f %10.0f\n" "$input" "$threads" "$elements" "$wall" \
            "$(awk -v e="$elements" -v w="$wall" 'BEGIN {print e / w}')" "$mem"
    done
done

# ---- end to end against VTK, and the I/O floor ------------------------------------------------
# Same uncompressed .nii input for both; .vtu out (binary appended, uncompressed) for both.
# vdbmesh runs its whole `mesh` command (components, FE sets and the quality summary included);
# --bare is the same command without those (`--min-volume 0 --no-quality`), and without the
# node relaxation that is on by default (`--relax 0`: VTK's clip does not improve its cells)...
# The spine also as MetaImage (uncompressed, as scanners export it; VTK's row is NIfTI's), and a
# micro-CT core: the trabecular phantom at 20 micron, int16, where the improvement stages are
# most of a run.
build-bench/vdbmesh phantom vertebra --dims 256,256,256 --noise 40 -o "$work/vertebra256.nii" -q
build-bench/vdbmesh phantom spine --dims 512,512,1000 --spacing 0.5,0.5,0.5 --noise 40 -o "$work/spine512.nii" -q
build-bench/vdbmesh phantom spine --dims 512,512,1000 --spacing 0.5,0.5,0.5 --noise 40 --uncompressed \
    -o "$work/spine512.mha" -q
build-bench/vdbmesh phantom trabecular --dims 300,300,300 --noise 40 --type int16 -o "$work/trabecular300.nii" -q
inputs=(vertebra256.nii:150 spine512.nii:150 spine512.mha:150 trabecular300.nii:500)
l3=../shared/data/tptbox-l3-ct/sub-ct_label-22_ct.nii.gz
if [ -f "$l3" ]; then
    gzip -dc "$l3" > "$work/l3ct.nii"
    inputs+=(l3ct.nii:250)
else
    echo "(the L3 CT is not here: $l3 is absent; its rows are skipped)"
fi
now() { date +%s.%N; }
echo "== end to end, .nii -> .vtu (median of $reps) =="
printf "%-18s %-22s %8s %10s %10s %12s %10s\n" input pipeline threads elements "wall s" "elements/s" "RSS MB"
for entry in "${inputs[@]}"; do
    input=${entry%%:*}
    iso=${entry##*:}
    if [ "${input##*.}" != nii ]; then
        # VTK's reader here is NIfTI's: the other formats are held against the .nii row above.
        printf "%-18s %-22s\n" "$input" "VTK clip: the .nii row"
    else
        walls=(); rss=(); cells=0
        for ((r = 0; r < reps; r++)); do
            rm -f "$work/vtk.vtu"
            line=$(/usr/bin/time -f "rss_kb=%M" build-bench/vtk_clip_pipeline "$work/$input" "$iso" "$work/vtk.vtu" 2>"$work/time.txt")
            walls+=("$(echo "$line" | sed 's/.*total_s=\([0-9.]*\).*/\1/')")
            rss+=("$(sed -n 's/rss_kb=//p' "$work/time.txt")")
            cells=$(echo "$line" | sed 's/cells=\([0-9]*\).*/\1/')
        done
        vtkWall=$(printf "%s\n" "${walls[@]}" | median)
        vtkRate=$(awk -v e="$cells" -v w="$vtkWall" 'BEGIN {print e / w}')
        printf "%-18s %-22s %8s %10d %10.3f %12.0f %10.0f\n" "$input" "VTK clip (.nii)" 1 "$cells" "$vtkWall" "$vtkRate" \
            "$(printf "%s\n" "${rss[@]}" | median | awk '{print $1 / 1024}')"
    fi
    for variant in full bare; do
        extra=()
        [ "$variant" = bare ] && extra=(--min-volume 0 --no-quality --relax 0)
        for threads in 1 2; do
            walls=(); rss=(); elements=0
            for ((r = 0; r < reps; r++)); do
                rm -f "$work/out.vtu"
                report="$work/r-$variant-$threads-$r.json"
                build-bench/vdbmesh mesh "$work/$input" --iso "$iso" --threads "$threads" "${extra[@]}" \
                    -o "$work/out.vtu" --report "$report" --profile -q >/dev/null
                walls+=("$(field "$report" total_wall_s)")
                rss+=("$(field "$report" peak_rss_mb)")
                elements=$(field "$report" elements)
            done
            wall=$(printf "%s\n" "${walls[@]}" | median)
            rate=$(awk -v e="$elements" -v w="$wall" 'BEGIN {print e / w}')
            printf "%-18s %-22s %8d %10d %10.3f %12.0f %10.0f   %.1fx VTK\n" "$input" "vdbmesh ($variant)" "$threads" \
                "$elements" "$wall" "$rate" "$(printf "%s\n" "${rss[@]}" | median)" \
                "$(awk -v a="$rate" -v b="$vtkRate" 'BEGIN {print a / b}')"
        done
    done
    # Where the default run's time goes: each stage's median wall and share of the total at 2
    # threads, the improvement stages (split + relax + quality) at 1 and 2 threads, and the
    # default run against the bare one (wall and peak RSS).
    python3 - "$work" "$reps" "$input" <<'PY'
import json, statistics as st, sys
work, reps, name = sys.argv[1], int(sys.argv[2]), sys.argv[3]
runs = {(v, t): [json.load(open('%s/r-%s-%d-%d.json' % (work, v, t, r))) for r in range(reps)]
        for v in ('full', 'bare') for t in (1, 2)}
med = lambda rows, f: st.median([f(r) for r in rows])
improve = lambda r: sum(r['timings_s'].get(k, 0.0) for k in ('split', 'relax', 'quality'))
total = med(runs['full', 2], lambda r: r['timings_s']['total'])
stages = [row['stage'] for row in runs['full', 2][0]['profile']['stages'] if row['stage'] != 'total']
shares = ', '.join('%s %.2f s %.0f%%' % (k, w, 100 * w / total) for k in stages
                   for w in [med(runs['full', 2], lambda r: r['timings_s'].get(k, 0.0))] if w >= 0.01 * total)
print('%-18s stages of the default run, 2 threads (of %.2f s): %s' % (name, total, shares))
one, two = med(runs['full', 1], improve), med(runs['full', 2], improve)
print('%-18s split+relax+quality: 1 thread %.3f s, 2 threads %.3f s, %.2fx' % (name, one, two, one / two))
wall = lambda v: med(runs[v, 2], lambda r: r['timings_s']['total'])
rss = lambda v: med(runs[v, 2], lambda r: r['peak_rss_mb'])
print('%-18s default / bare, 2 threads: wall %.2fx, peak RSS %.2fx' % (name, wall('full') / wall('bare'), rss('full') / rss('bare')))
PY
    # The I/O floor: reading the input's bytes and writing the output's, from and to the page
    # cache as both pipelines do (neither syncs).
    bytes=$(stat -c %s "$work/out.vtu")
    t0=$(now); cat "$work/$input" > /dev/null; t1=$(now)
    head -c "$bytes" /dev/zero > "$work/floor.bin"; t2=$(now)
    rm -f "$work/floor.bin"
    printf "%-18s I/O floor: read %d MB in %.3f s, write %d MB in %.3f s, together %.3f s\n" "$input" \
        "$(( $(stat -c %s "$work/$input") / 1000000 ))" "$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')" \
        "$(( bytes / 1000000 ))" "$(awk -v a="$t1" -v b="$t2" 'BEGIN {print b - a}')" "$(awk -v a="$t0" -v b="$t2" 'BEGIN {print b - a}')"
done
