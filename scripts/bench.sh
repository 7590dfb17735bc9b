#!/usr/bin/env bash
# Times whole runs of the performance scenes (cases/bench/*.json, the reference implementation's
# dam break) and writes results/performance.md beside the reference figures of that scene.
# Usage: scripts/bench.sh [--full | CASE.json[@SPEC]...] [--end-time T] [--repeat N] [--set key=value]... [--no-build]
#        scripts/bench.sh --report-only RECORDS.jsonl [--end-time T] [--set key=value]...
#   CASE     default: cases/bench/dam_break_{7k,59k,118k}.json
#   SPEC     comma-separated, per case: T (simulated seconds), covariance (run it with the
#            Gaussian covariance update on: the paper's whole pipeline), threads=N (OMP_NUM_THREADS),
#            repeat=N; e.g. cases/bench/dam_break_59k.json@covariance,threads=1
#   T        simulated seconds per run (default: the case's end time, 1 s)
#   N        runs per case (default 3); min and median are reported
#   --set    passed on to every `gsph run` (e.g. covariance.enabled=false) and noted in the report
#   --report-only  rewrites the report from the records of earlier runs (runs/bench/records.jsonl)
#   --full   the committed table's cases: 7k, 59k and 118k with and without the covariance update,
#            59k on one thread, 1M (0.05 s) and 2M (0.01 s) once each, and the default case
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
    --full)
      for size in 7k 59k 118k; do cases+=("cases/bench/dam_break_$size.json" "cases/bench/dam_break_$size.json@covariance"); done
      cases+=(cases/bench/dam_break_59k.json@threads=1 cases/bench/dam_break_59k.json@covariance,threads=1
              cases/bench/dam_break_1m.json@0.05,repeat=1 cases/bench/dam_break_1m.json@covariance,0.05,repeat=1
              cases/bench/dam_break_2m.json@0.01,repeat=1 cases/bench/dam_break_2m.json@covariance,0.01,repeat=1
              cases/default.json)
      shift ;;
    -h|--help) sed -n 2,15p "$0"; exit 0 ;;
    -*) echo "bench.sh: unknown option $1" >&2; exit 2 ;;
    *) cases+=("$1"); shift ;;
  esac
done
[ ${#cases[@]} -eq 0 ] && cases=(cases/bench/dam_break_7k.json cases/bench/dam_break_59k.json
                                  cases/bench/dam_break_118k.json)
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "bench.sh: --repeat expects a positive integer, got $repeat" >&2; exit 2; }

# Sets case_file, case_end_time, case_repeat, case_sets, threads and suffix from CASE.json[@SPEC];
# exits 2 on a bad one.
parse_case() {
  case_file="${1%@*}"
  local spec=""
  [ "$case_file" != "$1" ] && spec="${1##*@}"
  [ -f "$case_file" ] || { echo "bench.sh: no case file $case_file" >&2; exit 2; }
  case_end_time="$end_time"
  case_repeat="$repeat"
  case_sets=()
  threads=""
  suffix=""
  local items item
  IFS=',' read -ra items <<< "$spec"
  for item in "${items[@]}"; do
    case "$item" in
      covariance) case_sets+=(--set covariance.enabled=true); suffix+="+covariance" ;;
      threads=*) threads="${item#threads=}"; suffix+="+${threads}thread" ;;
      repeat=*) case_repeat="${item#repeat=}" ;;
      *) case_end_time="$item" ;;
    esac
  done
  [[ "$case_repeat" =~ ^[1-9][0-9]*$ ]] || { echo "bench.sh: $1: repeat expects a positive integer" >&2; exit 2; }
  [[ -z "$threads" || "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "bench.sh: $1: threads expects a positive integer" >&2; exit 2; }
  [[ -z "$case_end_time" || "$case_end_time" =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]] ||
    { echo "bench.sh: $1: unknown item in the spec (T, covariance, threads=N, repeat=N)" >&2; exit 2; }
}
for case_arg in "${cases[@]}"; do parse_case "$case_arg"; done  # every spec checked before any run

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
  parse_case "$case_arg"
  name="$(basename "$case_file" .json)$suffix"
  for k in $(seq 1 "$case_repeat"); do
    dir="$runs_root/$name/run_$k"
    rm -rf "$dir"
    mkdir -p "$(dirname "$dir")"
    load=$(uptime | sed 's/.*load average: //')
    set_args=("${overrides[@]}" "${case_sets[@]}")
    [ -n "$case_end_time" ] && set_args+=(--set "time.end_time_s=$case_end_time")
    thread_env=()
    [ -n "$threads" ] && thread_env=(env "OMP_NUM_THREADS=$threads")
    /usr/bin/time -v -o "$dir.time" "${thread_env[@]}" "$gsph" run "$case_file" -o "$dir" --quiet "${set_args[@]}" \
      > "$dir.log" 2>&1 || { echo "bench.sh: $name run $k failed (see $dir.log)" >&2; exit 1; }
    build=$("$gsph" info "$dir/run.h5" | sed -n 's/^  version *//p')
    /usr/bin/python3 - "$name" "$k" "$dir" "$load" "$case_file" "$build" "${threads:-default}" >> "$records" <<'EOF'
import csv, json, re, sys
name, k, run_dir, load, case_file, build, threads = sys.argv[1:]
effective = json.load(open(f"{run_dir}/case.json"))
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
    "covariance": bool(effective.get("covariance", {}).get("enabled", False)), "threads": threads,
    "frames": summary.get("frames", 0), "output_s": summary.get("output_wall_time_s", {}),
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

counts = [len(v) for v in by_case.values()]
usual = max(set(counts), key=counts.count)
others = [f"{k} {len(v)}" for k, v in by_case.items() if len(v) != usual]
runs_sentence = f"Each case ran {usual} times" + (f" (but {', '.join(others)})" if others else "")
out = []
out.append("# Performance: the reference dam break")
out.append("")
out.append("Generated by `scripts/bench.sh` (do not edit by hand). Scene: cases/bench/dam_break_*.json, "
           "the DFSPH reference implementation's dam break (1 m cube of water released in a 4 x 3 x 1.5 m "
           "tank, density tolerance 0.05 %, divergence 0.1 %, CFL factor 1, max dt 5 ms, cubic spline h = 4r) "
           "with Akinci 2012 boundary particles, and `default` (cases/default.json, the bundled scene as a fluid, "
           "with its frames) where listed; a name+covariance is the case with the Gaussian covariance update on, "
           f"name+1thread with OMP_NUM_THREADS=1; double precision, built for {instruction_set}; "
           f"{cores} cores, OpenMP threads: {threads}; "
           "simulated time per run: "
           f"{end_time}; case overrides: {overrides.replace('--set ', '') or 'none'}. {runs_sentence}; figures are min / median over "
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
           "not re-measured by this script; the reference's particle volume is 0.8 (2r)^3, as the bench "
           "cases set it, docs/findings/data/README.md). Rates in parentheses are derived here from "
           "the particle count and ms per step.")
out.append("")
out.append("| particles | boundary | steps | ms per step | M particle-steps/s | wall s per simulated s | "
           "density it./step | divergence it./step | memory per fluid particle |")
out.append("|---|---|---|---|---|---|---|---|---|")
out.append("| 6,859 | volume maps | | 11-12 | (0.57-0.62) | | | | |")
out.append("| 59,319 | volume maps | 471-473 | 80-107 | 0.55-0.74 | 38-51 | 4.9 | 2.1 | about 1.1 kB |")
out.append("| 59,319 | Akinci particles (177k, Poisson-disk sampling) | 468-469 | 96-113 (132 in an earlier run) | 0.52-0.62 (0.45) | 45-53 | 4.5 | 2.1 | |")
out.append("| 59,319 | Akinci particles (129k, regular sampling) | 498 | 95 | (0.62) | 47 | 4.2 | 2.0 | |")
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
           "every pair, W of the boundary pairs) and the periodic spatial reordering; update gaussians is "
           "the Gaussian covariance update with its stretch limit (not part of the reference's step; off "
           "in the bench scenes unless run as CASE+covariance).")
out.append("")
out.append("## The full pipeline: the Gaussian update and frame output (median run)")
out.append("")
out.append("Frame output is outside the steps: the seconds summary.json's output_wall_time_s gives per "
           "writer (VTK series, HDF5 archive with its checkpoint, PNG frame), over the frames written "
           "(frame 0 included); its share is of the run's wall time.")
out.append("")
out.append("| case | Gaussian update | steps | wall s per simulated s | ms per step | update share of the step | "
           "frames | VTK ms per frame | archive ms per frame | PNG ms per frame | frame output share of the run |")
out.append("|" + "---|" * 11)
for name, runs in by_case.items():
    runs_sorted = sorted(runs, key=lambda r: r["loop_wall_s"])
    r = runs_sorted[len(runs_sorted) // 2]
    if not r["stages"]:
        continue
    update = r["stages"].get("update_gaussians", 0) / max(sum(r["stages"].values()), 1e-300)
    frames = max(r.get("frames", 0), 1)
    out_s = r.get("output_s", {})
    per_frame = lambda key: f"{1e3 * out_s[key] / frames:.1f}" if key in out_s else "-"
    output_share = sum(v for k, v in out_s.items()) / r["run_wall_s"] if r["run_wall_s"] > 0 else 0
    out.append(f"| {name} | {'on' if r.get('covariance') else 'off'} | {r['steps']} | "
               f"{wall_per_sim(r):.1f} | {ms_per_step(r):.1f} | {100 * update:.1f} % | {r.get('frames', 0)} | "
               f"{per_frame('vtk')} | {per_frame('archive')} | {per_frame('png')} | {100 * output_share:.1f} % |")
out.append("")
threaded = [(name, runs) for name, runs in by_case.items() if name.endswith("+1thread")]
if threaded:
    out.append("## One thread against the default (best runs)")
    out.append("")
    out.append("| case | ms per step, 1 thread | ms per step, default threads | speed-up |")
    out.append("|---|---|---|---|")
    for name, runs in threaded:
        base_name = name[: -len("+1thread")]
        if base_name not in by_case:
            continue
        one = min(ms_per_step(r) for r in runs)
        default = min(ms_per_step(r) for r in by_case[base_name])
        out.append(f"| {base_name} | {one:.1f} | {default:.1f} | {one / default:.2f} |")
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
