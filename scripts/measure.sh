#!/usr/bin/env bash
# Measure what the docs promise about time, on this machine, and write the table the docs
# link (docs/timings.md by default): the release build from scratch, `dragon solve`, the
# max-speed map, `dragon perform` on the figure-eight route and, with --tests, the first
# `cargo test --workspace`. Each command's wall time and CPU time (user + system) come from
# hyperfine where it can repeat the command, and from /usr/bin/time for the builds, which
# are run once. The machine's load before and after goes into the file, since a shared
# machine can make every number several times slower.
#
#   scripts/measure.sh [--tests] [--runs N] [--out FILE] [--target DIR]
#
# Needs hyperfine and GNU time (Debian: apt-get install -y hyperfine time).
set -euo pipefail
cd "$(dirname "$0")/.."

runs=3
with_tests=false
out=docs/timings.md
target=target/measure
while [ $# -gt 0 ]; do
  case "$1" in
    --tests) with_tests=true ;;
    --runs) runs="$2"; shift ;;
    --out) out="$2"; shift ;;
    --target) target="$2"; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "measure.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
for tool in hyperfine /usr/bin/time python3; do
  command -v "$tool" >/dev/null || { echo "measure.sh: $tool is missing (apt-get install -y hyperfine time)" >&2; exit 2; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows="$work/rows.tsv"
: >"$rows"
loadavg() { cut -d' ' -f1-3 /proc/loadavg; }
# The whole machine's busy time (user, nice, system, irq, softirq) and the time a virtual
# machine's host gave to others (steal), in clock ticks: against the script's own CPU time
# they tell whether anything else ran meanwhile.
busy_ticks() { awk '/^cpu /{print $2 + $3 + $4 + $7 + $8, $9}' /proc/stat; }
load_before=$(loadavg)
busy_before=$(busy_ticks)
started_epoch=$(date +%s.%N)
started=$(date -u '+%Y-%m-%d %H:%M UTC')

# One row: label, command as shown, wall median, wall min, wall max, CPU mean, runs.
row() { printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >>"$rows"; }

# A command run once under GNU time: its wall and user + system seconds.
once() {
  local label="$1" shown="$2"; shift 2
  echo "measure.sh: $label ..." >&2
  /usr/bin/time -f '%e %U %S' -o "$work/time" "$@" >"$work/once.log" 2>&1 || {
    tail -20 "$work/once.log" >&2; echo "measure.sh: $label failed" >&2; exit 1; }
  read -r wall user sys <"$work/time"
  local cpu
  cpu=$(python3 -c "print($user + $sys)")
  row "$label" "$shown" "$wall" "$wall" "$wall" "$cpu" 1
}

# A command repeated by hyperfine (one warm-up run first, so the page cache is warm).
repeated() {
  local label="$1" shown="$2" command="$3"
  echo "measure.sh: $label ($runs runs) ..." >&2
  hyperfine --style none --warmup 1 --runs "$runs" --export-json "$work/h.json" \
    --command-name "$label" "$command" >&2
  python3 - "$work/h.json" "$label" "$shown" "$runs" >>"$rows" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
print("\t".join([sys.argv[2], sys.argv[3], f"{r['median']:.3f}", f"{r['min']:.3f}",
                 f"{r['max']:.3f}", f"{r['user'] + r['system']:.3f}", sys.argv[4]]))
PY
}

# The release build from scratch, in a target directory of its own.
rm -rf "$target"
once "release build from scratch" "cargo build --release -p dragon-cli" \
  env CARGO_TARGET_DIR="$target" cargo build --release --locked -p dragon-cli
dragon="$(cd "$target" && pwd)/release/dragon"

cp -r routes "$work/routes"
cd "$work"
repeated "\`dragon solve\`" "dragon solve" "$dragon solve --out solve-out"
repeated "the max-speed map (735 points)" \
  "dragon map --x turn.radius_m=2.8:4.5:0.05 --y turn.ratio=1:3:0.1 --z max-speed.head_speed_m_s" \
  "$dragon map --x turn.radius_m=2.8:4.5:0.05 --y turn.ratio=1:3:0.1 --z max-speed.head_speed_m_s --out map-out"
repeated "\`dragon perform\` on the figure-eight" "dragon perform --route routes/figure-eight.toml" \
  "$dragon perform --route routes/figure-eight.toml --out perform-out"
cd - >/dev/null

if $with_tests; then
  # The first test run after the release build: it compiles the test profile of everything,
  # then runs every test.
  once "first \`cargo test --workspace\`" "cargo test --workspace" \
    env CARGO_TARGET_DIR="$target" cargo test --workspace --locked
fi
load_after=$(loadavg)
busy_after=$(busy_ticks)
elapsed_s=$(python3 -c "import time; print(time.time() - $started_epoch)")
# The user and system time of every command this script ran and waited for (in this shell:
# a subshell's `times` starts from zero).
times >"$work/times"
own_cpu=$(tail -n 1 "$work/times")

mkdir -p "$(dirname "$out")"
MEASURE_OUT="$out" MEASURE_BUSY="$busy_before $busy_after" MEASURE_OWN="$own_cpu" \
  MEASURE_ELAPSED="$elapsed_s" \
  python3 - "$rows" "$started" "$load_before" "$load_after" "$runs" $with_tests >"$out" <<'PY'
import os, platform, re, subprocess, sys

rows_path, started, before, after, runs, with_tests = sys.argv[1:]
def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except OSError:
        return "?"
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
mem_gib = int(next(l.split()[1] for l in open("/proc/meminfo") if l.startswith("MemTotal"))) / 2**20
def seconds(x):
    x = float(x)
    if x >= 60:
        return f"{x:.0f} s ({int(x // 60)} min {x % 60:.0f} s)"
    return f"{x:.2f} s" if x >= 1 else f"{x * 1000:.0f} ms"
print("# Timings\n")
print("Written by `scripts/measure.sh`; do not edit by hand, run the script again.\n")
print(f"- date: {started}")
print(f"- machine: {sh('nproc')} cores ({cpu}), {mem_gib:.0f} GiB of memory, {platform.system()} {platform.release()}")
# The table being written is itself a tracked file, so it does not count as a change.
dirty = " with uncommitted changes" if sh(f"git status --porcelain --untracked-files=no -- . ':(exclude){os.environ['MEASURE_OUT']}'") else ""
print(f"- toolchain: {sh('rustc --version')}; commit {sh('git rev-parse --short HEAD') or '?'}{dirty}")
print(f"- load average (1, 5, 15 min): {before} before, {after} after")
ncores = int(sh("nproc") or "1")
# The load average counts this script's own two-thread runs, so it cannot say whether the
# machine was shared; the busy time of the whole machine less the script's own can.
busy = [float(x) for x in os.environ["MEASURE_BUSY"].split()]
tick = os.sysconf("SC_CLK_TCK")
machine_s, steal_s = (busy[2] - busy[0]) / tick, (busy[3] - busy[1]) / tick
own_s = sum(int(m) * 60 + float(sec) for m, sec in re.findall(r"(\d+)m([\d.]+)s", os.environ["MEASURE_OWN"]))
elapsed = float(os.environ["MEASURE_ELAPSED"])
others_s = max(0.0, machine_s - own_s)
print(f"- CPU time over the {elapsed:.0f} s of the run: {machine_s:.0f} s on the whole machine,"
      f" {own_s:.0f} s of it this script's own commands, {others_s:.0f} s everything else;"
      f" the virtual machine's host took {steal_s:.0f} s from it (steal)")
if others_s > 0.02 * ncores * elapsed:
    print(f"- **the machine was shared while this ran** ({others_s:.0f} CPU-seconds of other work):"
          " the wall times are longer than on an idle machine; the CPU times are less affected,"
          " but still inflated by contention for caches and memory")
else:
    print("- the machine was otherwise idle (other work under 2 % of its CPU time)")
print()
print("| what | command | wall time | CPU time (user + system) | runs |")
print("|---|---|---|---|---|")
for line in open(rows_path):
    label, shown, median, lo, hi, cpu_s, n = line.rstrip("\n").split("\t")
    wall = seconds(median) if n == "1" else f"{seconds(median)} (median; {seconds(lo)} – {seconds(hi)})"
    print(f"| {label} | `{shown}` | {wall} | {seconds(cpu_s)} | {n} |")
if with_tests != "true":
    print("| first `cargo test --workspace` | `cargo test --workspace` | not measured in this run (`--tests`) | | |")
print()
print("Builds run once, under GNU time, in a fresh target directory. Each `dragon` command runs"
      " in a temporary directory with a copy of `routes/`, once to warm up, then"
      f" {runs} times under hyperfine; the wall time is the median (and the range) of those runs"
      " and the CPU time the mean of user + system seconds, which exceeds the wall time when"
      " the command uses both cores.")
PY
echo "measure.sh: wrote $out" >&2
