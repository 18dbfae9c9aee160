#!/usr/bin/env bash
# Measure `dragon map` on this machine and print the tables docs/performance.md quotes, as
# Markdown on stdout (progress on stderr):
#
#   1. points per second for each answer kind, on all cores: one small map per kind, its
#      wall time (`elapsed_s` of `dragon map --json`) and its CPU time (the sidecar's
#      `run.cpu_time_s`);
#   2. the parallel efficiency: one map on one rayon thread and on two
#      (RAYON_NUM_THREADS), the ratio of their wall times;
#   3. with --slurm (as root, with the Debian packages slurm-wlm and munge), the Slurm array
#      against one process: the 40-point minimum-pitch map of the Slurm test, once as one
#      process and once as a 4-task array of examples/slurm/map.sbatch on the one-node
#      cluster of scripts/slurm-local.sh (`sbatch --wait`, from submission to return), and
#      whether the merged map.csv equals the single run's byte for byte.
#
#   scripts/measure-maps.sh [--slurm] [--dragon PATH] [--repeat N]
#
# --dragon: the binary to measure (default: target/release/dragon, built first with
# `cargo build --release -p dragon-cli`). --repeat: run each map N times and keep the
# fastest (default 1). The load average before and after each table is printed with it:
# on a shared machine the wall times, and so the efficiency, mean little; the CPU times less
# so.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)

slurm=false
dragon=""
repeat=1
while [ $# -gt 0 ]; do
  case "$1" in
    --slurm) slurm=true ;;
    --dragon) dragon="$2"; shift ;;
    --repeat) repeat="$2"; shift ;;
    -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "measure-maps.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
case "$repeat" in
  ''|*[!0-9]*|0) echo "measure-maps.sh: --repeat must be a whole number of at least 1" >&2; exit 2 ;;
esac
command -v python3 >/dev/null || { echo "measure-maps.sh: python3 is missing" >&2; exit 2; }
if [ -z "$dragon" ]; then
  echo "measure-maps.sh: cargo build --release -p dragon-cli ..." >&2
  cargo build --release --locked -p dragon-cli >&2
  dragon="$repo/target/release/dragon"
fi
dragon=$(cd "$(dirname "$dragon")" && pwd)/$(basename "$dragon")
[ -x "$dragon" ] || { echo "measure-maps.sh: $dragon is not an executable" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# munged runs as the munge user when this runs as root; it must reach its directory below.
chmod 711 "$work"
cp -r routes "$work/routes"
loadavg() { cut -d' ' -f1-3 /proc/loadavg; }

# One map, the fastest of --repeat runs: prints "points wall_s cpu_s threads". With THREADS
# set, on that many rayon threads.
THREADS=""
map_run() {
  local out="$1"; shift
  local best=""
  for _ in $(seq "$repeat"); do
    rm -rf "$work/$out"
    (cd "$work" && env ${THREADS:+RAYON_NUM_THREADS=$THREADS} "$dragon" map "$@" --out "$out" \
      --json >"$out.json" 2>"$out.log") || {
      tail -5 "$work/$out.log" >&2; echo "measure-maps.sh: dragon map $* failed" >&2; exit 1; }
    local line
    line=$(python3 - "$work/$out.json" "$work/$out/map.json" <<'PY'
import json, sys
run, side = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print(run["computed"], run["elapsed_s"], side["run"]["cpu_time_s"], run["threads"])
PY
)
    if [ -z "$best" ] || awk -v a="$line" -v b="$best" \
      'BEGIN { split(a, x, " "); split(b, y, " "); exit !(x[2] < y[2]) }'; then
      best=$line
    fi
  done
  echo "$best"
}

# 1. Points per second per answer kind.
kinds=(
  "turn.length_m|--x turn.radius_m=3:5:0.01 --y turn.ratio=1:3:0.01"
  "collide.time_s|--x coil.pitch_m=0.45:0.6:0.01 --y dragon.width_m=0.25:0.35:0.02"
  "max-speed.head_speed_m_s|--x turn.radius_m=4:4.5:0.05 --y turn.ratio=1:1.5:0.1"
  "min-pitch.pitch_m|--x turn.radius_m=4.5:5.5:0.5 --y dragon.width_m=0.25:0.3:0.05"
  "perform.head_speed_limit_m_s|--x turn.radius_m=4.5:5.5:0.25"
  "perform.first_contact_s|--x turn.radius_m=4.5:5.5:0.25"
  "turn.shortest_radius_m|--x turn.ratio=1:2:0.25"
)
before=$(loadavg)
rows=""
for entry in "${kinds[@]}"; do
  answer=${entry%%|*}
  axes=${entry#*|}
  echo "measure-maps.sh: $answer ..." >&2
  # shellcheck disable=SC2086
  read -r points wall cpu threads < <(map_run "kind" $axes --z "$answer")
  rows+=$(python3 - "$answer" "$axes" "$points" "$wall" "$cpu" "$threads" <<'PY'
import sys
answer, axes, points, wall, cpu, threads = sys.argv[1:]
points, wall, cpu = int(points), float(wall), float(cpu)
def rate(n, s):
    r = n / max(s, 1e-9)
    return f"{r:,.0f}".replace(",", " ") if r >= 100 else f"{r:.3g}"
print(f"| `{answer}` | `{axes}` | {points} | {threads} | {wall:.2f} | {cpu:.2f} | {rate(points, wall)} | {rate(points, cpu)} |")
PY
)$'\n'
done
after=$(loadavg)
cat <<EOF
## Points per second per answer kind

\`dragon map … --json\` with \`$dragon\`, on $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores,
load average $before before and $after after; the fastest of $repeat run(s) per map. Wall is
\`elapsed_s\`, CPU the sidecar's \`run.cpu_time_s\`.

| answer | map | points | threads | wall s | CPU s | points/s | points/CPU-s |
|---|---|---|---|---|---|---|---|
$rows
EOF

# 2. Parallel efficiency: the same map on one thread and on two.
eff_axes=(--x turn.radius_m=4:4.5:0.05 --y turn.ratio=1:1.5:0.1 --z max-speed.head_speed_m_s)
before=$(loadavg)
echo "measure-maps.sh: parallel efficiency, 1 thread ..." >&2
THREADS=1
read -r p1 w1 c1 _ < <(map_run "one" "${eff_axes[@]}")
echo "measure-maps.sh: parallel efficiency, 2 threads ..." >&2
THREADS=2
read -r p2 w2 c2 _ < <(map_run "two" "${eff_axes[@]}")
THREADS=""
cmp -s "$work/one/map.csv" "$work/two/map.csv" && same="identical" || same="DIFFERENT"
after=$(loadavg)
python3 - "$p1" "$w1" "$c1" "$p2" "$w2" "$c2" "$same" "$before" "$after" "${eff_axes[*]}" <<'PY'
import sys
p1, w1, c1, p2, w2, c2 = (float(x) for x in sys.argv[1:7])
same, before, after, axes = sys.argv[7:]
print("## Parallel efficiency on 2 threads\n")
print(f"`dragon map {axes}` ({p1:.0f} points), load average {before} before and {after} after;"
      f" the two runs' `map.csv` are {same}.\n")
print("| threads | wall s | CPU s |\n|---|---|---|")
print(f"| 1 | {w1:.2f} | {c1:.2f} |")
print(f"| 2 | {w2:.2f} | {c2:.2f} |\n")
print(f"Speed-up on 2 threads: **{w1 / w2:.2f}×** (target ≥ 1.8×); parallel efficiency {w1 / w2 / 2:.0%}.\n")
PY

# 3. The Slurm array against one process.
if $slurm; then
  axes=(--x turn.radius_m=4.5:6.4:0.1 --y dragon.width_m=0.25:0.3:0.05 --z min-pitch.pitch_m)
  before=$(loadavg)
  echo "measure-maps.sh: Slurm, one process ..." >&2
  read -r sp sw sc _ < <(map_run "single" "${axes[@]}")
  mkdir -p "$work/array" "$work/bin"
  ln -s "$dragon" "$work/bin/dragon"
  cat >"$work/array.sh" <<EOF
#!/usr/bin/env bash
set -euo pipefail
cd "$work/array"
export PATH="$work/bin:\$PATH"
start=\$(date +%s.%N)
sbatch --wait --array=1-4 --export=ALL,SHARDS=4 "$repo/examples/slurm/map.sbatch" ${axes[*]} >/dev/null
end=\$(date +%s.%N)
python3 -c "print(\$end - \$start)" >"$work/array-wall"
dragon map --merge shards/map-*-of-4.csv --out merged >/dev/null 2>&1
EOF
  chmod +x "$work/array.sh"
  echo "measure-maps.sh: Slurm, 4-task array ..." >&2
  "$repo/scripts/slurm-local.sh" "$work/cluster" "$work/array.sh" >&2
  after=$(loadavg)
  cmp -s "$work/single/map.csv" "$work/array/merged/map.csv" && same="identical (cmp)" || same="DIFFERENT"
  python3 - "$sp" "$sw" "$sc" "$(cat "$work/array-wall")" "$work/array/merged/map.json" "$same" "$before" "$after" "${axes[*]}" <<'PY'
import json, sys
points, wall, cpu, array_wall = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
merged = json.load(open(sys.argv[5]))
same, before, after, axes = sys.argv[6:]
total = merged["run"]["total_cpu_time_s"]
print("## The Slurm array against one process\n")
print(f"`dragon map {axes}` ({points:.0f} points), load average {before} before and {after}"
      " after; the array is `examples/slurm/map.sbatch` as 4 tasks (`sbatch --wait"
      " --array=1-4`) on the one-node cluster of `scripts/slurm-local.sh`, timed from"
      f" submission to return. The merged `map.csv` and the single run's are {same}.\n")
print("| run | wall s | CPU s |\n|---|---|---|")
print(f"| one process | {wall:.2f} | {cpu:.2f} |")
print(f"| 4-task array | {array_wall:.2f} | {total:.2f} (all tasks) |\n")
PY
fi
