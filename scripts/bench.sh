#!/usr/bin/env bash
# Times whole runs of the performance scenes (cases/bench/*.json, the reference implementation's
# dam break) and writes results/performance.md beside the reference figures of that scene.
# Usage: scripts/bench.sh [CASE.json...] [--end-time T] [--repeat N] [--set key=value]... [--no-build]
#        scripts/bench.sh --report-only RECORDS.jsonl [--end-time T] [--set key=value]...
#   CASE     default: cases/bench/dam_break_{7k,59k,118k}.json; CASE.json@T sets that case's T
#   T        simulated seconds per run (default: the case's end time, 1 s)
#   N        runs per case (default 3); min and median are reported
#   --set    passed on to every `gsph run` (e.g. covariance.enabled=false) and noted in the report
#   --report-only  rewrites the report from the records of earlier runs (runs/bench/records.jsonl)
# OpenMP threads sleep at barriers (OMP_WAIT_POLICY=passive unless set): on a shared machine the
# default spinning keeps a core busy while the other thread waits for its time slice (measured on
# the 59k scene under load 4-6 on 2 cores: 250-290 ms per step spinning, 86-92 ms passive).
# GSPH_BUILD_DIR=dir builds only the gsph target there instead of scripts/build.sh's full build;
# GSPH_BENCH_REPORT=file writes the table there instead of results/performance.md.
set -euo pipefail
cd "$(dirname "$0")/.."

export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
cases=()
end_time=""
repeat=3
build=1
overrides=()
report_only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --end-time) end_time="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --set) overrides+=(--set "$2"); shift 2 ;;
    --no-build) build=0; shift ;;
    --report-only) report_only="$2"; build=0; shift 2 ;;
    -h|--help) sed -n 2,8p "$0"; exit 0 ;;
    -*) echo "bench.sh: unknown option $1" >&2; exit 2 ;;
    *) cases+=("$1"); shift ;;
  esac
done
[ ${#cases[@]} -eq 0 ] && cases=(cases/bench/dam_break_7k.json cases/bench/dam_break_59k.json
                                  cases/bench/dam_break_118k.json)
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "bench.sh: --repeat expects a positive integer, got $repeat" >&2; exit 2; }

report="${GSPH_BENCH_REPORT:-results/performance.md}"
runs_root=runs/bench
records="$runs_root/records.jsonl"
build_dir="${GSPH_BUILD_DIR:-build}"
if [ "$build" = 1 ]; then
  if [ -n "${GSPH_BUILD_DIR:-}" ]; then
    cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$build_dir" -j "$(nproc)" --target gsph rasterize_bench
  else
    bash scripts/build.sh
  fi
fi
mkdir -p "$runs_root" "$(dirname "$report")"
if [ -n "$report_only" ]; then
  [ -f "$report_only" ] || { echo "bench.sh: no records file $report_only" >&2; exit 2; }
  records="$report_only"
  cases=()
else
  gsph="$build_dir/src/app/gsph"
  [ -x "$gsph" ] || { echo "bench.sh: $gsph not found (build first)" >&2; exit 2; }
  : > "$records"
fi
for case_arg in "${cases[@]}"; do
  case_file="${case_arg%@*}"
  case_end_time="$end_time"
  [ "$case_file" != "$case_arg" ] && case_end_time="${case_arg##*@}"
  [ -f "$case_file" ] || { echo "bench.sh: no case file $case_file" >&2; exit 2; }
  name=$(basename "$case_file" .json)
  for k in $(seq 1 "$repeat"); do
    dir="$runs_root/$name/run_$k"
    rm -rf "$dir"
    mkdir -p "$(dirname "$dir")"
    load=$(uptime | sed 's/.*load average: //')
    set_args=("${overrides[@]}")
    [ -n "$case_end_time" ] && set_args+=(--set "time.end_time_s=$case_end_time")
    /usr/bin/time -v -o "$dir.time" "$gsph" run "$case_file" -o "$dir" --quiet "${set_args[@]}" \
      > "$dir.log" 2>&1 || { echo "bench.sh: $name run $k failed (see $dir.log)" >&2; exit 1; }
    # The build that ran, as the binary states it in its archive: "0.1.0 (git ..., x86-64-v3)".
    build=$("$gsph" info "$dir/run.h5" | sed -n 's/^  version *//p')
    /usr/bin/python3 - "$name" "$k" "$dir" "$load" "$case_file" "$build" >> "$records" <<'EOF'
import csv, json, re, sys
name, k, run_dir, load, case_file, build = sys.argv[1:]
summary = json.load(open(f"{run_dir}/summary.json"))
rows = list(csv.DictReader(open(f"{run_dir}/stats.csv")))
time_v = open(f"{run_dir}.time").read()
rss_kib = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", time_v).group(1))
elapsed = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", time_v).group(1)
seconds = 0.0
for part in elapsed.split(":"):
    seconds = 60 * seconds + float(part)
steps = len(rows)
print(json.dumps({
    "case": name, "case_file": case_file, "run": int(k), "load_before": load, "build": build,
    "particles": summary["fluid_particles"], "boundary_particles": summary["boundary_particles"],
    # The steps' own time: the sum of the stage times (the run's wall_time_s also holds the first
    # frame's output, which is large at 1M particles and few steps).
    "steps": steps, "time_s": summary["time_s"],
    "loop_wall_s": sum(summary["stage_wall_time_s"].values()) if "stage_wall_time_s" in summary
                   else summary["wall_time_s"],
    "run_wall_s": summary["wall_time_s"],
    "process_wall_s": seconds, "peak_rss_bytes": rss_kib * 1024,
    "density_iterations": sum(int(r["density_iterations"]) for r in rows) / max(steps, 1),
    "divergence_iterations": sum(int(r["divergence_iterations"]) for r in rows) / max(steps, 1),
    "stages": summary.get("stage_wall_time_s", {}),
}))
EOF
    tail -n 1 "$records" | /usr/bin/python3 -c '
import json, sys
r = json.loads(sys.stdin.read())
ms = 1e3 * r["loop_wall_s"] / r["steps"]
rate = r["particles"] * r["steps"] / r["loop_wall_s"] / 1e6
print("%s run %d: %d steps, %.1f ms/step, %.3f M particle-steps/s (load before: %s)"
      % (r["case"], r["run"], r["steps"], ms, rate, r["load_before"]))'
  done
done

# The renderer: 1M Gaussians of SH degree 3 at 800 x 800 and the donut scene, 3 repetitions.
render_json="$(dirname "$records")/render.json"
if [ -z "$report_only" ]; then
  render_bench="$build_dir/bench/rasterize_bench"
  if [ -x "$render_bench" ]; then
    load=$(uptime | sed 's/.*load average: //')
    "$render_bench" --benchmark_filter='BM_Rasterize(SphereShell/gaussians:1000000/sh_degree:3|Donut)/' \
      --benchmark_repetitions=3 --benchmark_format=json > "$render_json.tmp" 2> "$render_json.log" ||
      { echo "bench.sh: rasterize_bench failed (see $render_json.log)" >&2; exit 1; }
    /usr/bin/python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); d["load_before"] = sys.argv[2]; json.dump(d, open(sys.argv[1], "w"))' \
      "$render_json.tmp" "$load"
    mv "$render_json.tmp" "$render_json"
    echo "renderer: see $render_json"
  else
    echo "bench.sh: $render_bench not built: no renderer figures" >&2
    rm -f "$render_json"
  fi
fi

/usr/bin/python3 - "$records" "${end_time:-per case, see the simulated s column}" "$(nproc)" "${overrides[*]:-}" \
  "${OMP_NUM_THREADS:-default (one per core)}, OMP_WAIT_POLICY=$OMP_WAIT_POLICY" "$render_json" \
  > "$report" <<'EOF'
import json, os, re, statistics, sys
records = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
end_time, cores, overrides, threads, render_json = sys.argv[2:7]
# The instruction set (cmake/instruction_set.cmake) of the binaries that ran, from their version
# strings "0.1.0 (git ..., ISA)"; records of older runs carry none.
isas = sorted({m.group(1) for r in records
               for m in [re.search(r", ([^,()]+)\)$", r.get("build", ""))] if m})
instruction_set = " / ".join(isas) or "unknown"
by_case = {}
for r in records:
    by_case.setdefault(r["case"], []).append(r)

def rate(r): return r["particles"] * r["steps"] / r["loop_wall_s"]
def ms_per_step(r): return 1e3 * r["loop_wall_s"] / r["steps"]
def wall_per_sim(r): return r["loop_wall_s"] / r["time_s"]
def min_med(values, fmt):
    return f"{fmt.format(min(values))} / {fmt.format(statistics.median(values))}"

out = []
out.append("# Performance: the reference dam break")
out.append("")
out.append("Generated by `scripts/bench.sh` (do not edit by hand). Scene: cases/bench/dam_break_*.json, "
           "the DFSPH reference implementation's dam break (1 m cube of water released in a 4 x 3 x 1.5 m "
           "tank, density tolerance 0.05 %, divergence 0.1 %, CFL factor 1, max dt 5 ms, cubic spline h = 4r) "
           f"with Akinci 2012 boundary particles; double precision, built for {instruction_set}; "
           f"{cores} cores, OpenMP threads: {threads}; "
           "simulated time per run: "
           f"{end_time}; case overrides: {overrides.replace('--set ', '') or 'none'}. Each case ran {len(next(iter(by_case.values())))} times; figures are min / median over "
           "the runs. Times are of the steps (the sum of summary.json's stage_wall_time_s: full steps "
           "including neighbour search, without setup and frame output); "
           "peak memory is the process's maximum resident set (`/usr/bin/time -v`), divided by the fluid "
           "particle count (boundary particles included in the memory, not in the count).")
out.append("")
out.append("| case | fluid particles | boundary particles | simulated s | steps | wall s per simulated s | ms per step | "
           "M particle-steps/s | ns per particle-step | density it./step | divergence it./step | "
           "peak RSS MiB | bytes per fluid particle | load average before each run (1, 5, 15 min) |")
out.append("|" + "---|" * 14)
for name, runs in by_case.items():
    r0 = runs[0]
    rates = [rate(r) for r in runs]
    out.append(
        f"| {name} | {r0['particles']:,} | {r0['boundary_particles']:,} | {r0['time_s']:.3f} | "
        f"{'/'.join(sorted({str(r['steps']) for r in runs}))} | "
        f"{min_med([wall_per_sim(r) for r in runs], '{:.1f}')} | "
        f"{min_med([ms_per_step(r) for r in runs], '{:.1f}')} | "
        f"{max(rates) / 1e6:.3f} / {statistics.median(rates) / 1e6:.3f} | "
        f"{1e9 / max(rates):.0f} / {1e9 / statistics.median(rates):.0f} | "
        f"{statistics.median([r['density_iterations'] for r in runs]):.2f} | "
        f"{statistics.median([r['divergence_iterations'] for r in runs]):.2f} | "
        f"{min_med([r['peak_rss_bytes'] / 2**20 for r in runs], '{:.0f}')} | "
        f"{min_med([r['peak_rss_bytes'] / r['particles'] for r in runs], '{:.0f}')} | "
        f"{'; '.join(r['load_before'] for r in runs)} |")
out.append("")
out.append("Rates: best / median run (best = the min of the times). Iterations: median over runs of the "
           "per-step mean.")
out.append("")
out.append("## Reference figures (measured separately, SPlisHSPlasH 2.16)")
out.append("")
out.append("Single precision, AVX2, OpenMP, 2 cores, the same scene simulated for 1 s ("
           "not re-measured by this script). Rates in parentheses are derived here from "
           "the particle count and ms per step.")
out.append("")
out.append("| particles | boundary | steps | ms per step | M particle-steps/s | wall s per simulated s | "
           "density it./step | divergence it./step | memory per fluid particle |")
out.append("|---|---|---|---|---|---|---|---|---|")
out.append("| 6,859 | volume maps | | 11-12 | (0.57-0.62) | | | | |")
out.append("| 59,319 | volume maps | 473 | 86-107 | 0.55-0.69 | 41-51 | 4.9 | 2.1 | about 1.1 kB |")
out.append("| 59,319 | Akinci particles (177k) | | 132 | 0.45 | | | | |")
out.append("| 117,649 | volume maps | | 236 | (0.50) | | | | |")
out.append("")
out.append("Reference breakdown at 59k: neighbour search 40-49 % of the step, density solve 22-27 %, "
           "divergence solve 12-18 %.")
out.append("")
out.append("## Time per stage (median run, percent of the step loop)")
out.append("")
stage_names = ["neighbor_search", "density_and_factor", "non_pressure_forces", "density_solve",
               "advect", "divergence_solve", "update_gaussians", "other"]
out.append("| case | " + " | ".join(s.replace("_", " ") for s in stage_names) + " | ms per step |")
out.append("|" + "---|" * (len(stage_names) + 2))
for name, runs in by_case.items():
    runs_sorted = sorted(runs, key=lambda r: r["loop_wall_s"])
    r = runs_sorted[len(runs_sorted) // 2]
    if not r["stages"]:
        continue
    total = sum(r["stages"].get(s, 0) for s in stage_names)
    cells = [f"{100 * r['stages'].get(s, 0) / total:.1f}" for s in stage_names]
    out.append(f"| {name} | " + " | ".join(cells) + f" | {ms_per_step(r):.1f} |")
out.append("")
out.append("Neighbor search includes the grid, both neighbour lists, the pair kernel table (grad W of "
           "every pair, W of the boundary pairs) and the periodic spatial reordering; post-step hooks are the Gaussian covariance update (not part of the "
           "reference's step; off in these scenes unless --set covariance.enabled=true).")
out.append("")
out.append("## Cost per particle-step against particle count")
out.append("")
base = by_case.get("dam_break_59k")
out.append("| case | fluid particles | ns per particle-step (best run) | relative to 59k |")
out.append("|---|---|---|---|")
for name, runs in sorted(by_case.items(), key=lambda kv: kv[1][0]["particles"]):
    ns = 1e9 / max(rate(r) for r in runs)
    rel = f"{ns / (1e9 / max(rate(r) for r in base)):.2f}" if base else "-"
    out.append(f"| {name} | {runs[0]['particles']:,} | {ns:.0f} | {rel} |")
out.append("")
if os.path.exists(render_json):
    render = json.load(open(render_json))
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    by_bench = {}
    for b in render["benchmarks"]:
        if b.get("run_type") == "iteration":
            by_bench.setdefault(b["run_name"], []).append(b)
    out.append("## Renderer (bench/rasterize_bench)")
    out.append("")
    out.append("One frame: projection, SH colour, tile binning and sorting, front-to-back compositing; "
               f"{render['context'].get('num_cpus', '?')} CPUs, 2 OpenMP threads (fixed in the bench), "
               f"load average before: {render.get('load_before', '?')}. CPU time is the process's (both "
               "threads); figures are min / median of 3 repetitions.")
    out.append("")
    out.append("| scene | wall ms per frame | CPU ms per frame | tile entries per Gaussian |")
    out.append("|---|---|---|---|")
    for name, runs in by_bench.items():
        ms = lambda b, key: b[key] * scale[b["time_unit"]]
        label = name.replace("BM_Rasterize", "").replace("/process_time/real_time", "")
        tiles = runs[0].get("tile_entries_per_gaussian", "")
        out.append(f"| {label} | {min_med([ms(b, 'real_time') for b in runs], '{:.0f}')} | "
                   f"{min_med([ms(b, 'cpu_time') for b in runs], '{:.0f}')} | "
                   f"{tiles if tiles == '' else f'{tiles:.2f}'} |")
    out.append("")
    out.append("SphereShell: Gaussians on a sphere shell filling an 800 x 800 view (the renderer's "
               "target: 1M Gaussians of SH degree 3 in under 1 s on 2 cores). Donut: the bundled trained "
               "scene.")
    out.append("")
print("\n".join(out))
EOF
cat "$report"
