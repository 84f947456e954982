#!/usr/bin/env bash
# Runs one of the Fig. 1 series of Table II (11 runs, value_i = first * factor^(i-1)) and prints
# the classification of every run as a table. See docs/classification.md.
#
#   scripts/classify_series.sh SERIES OUT_DIR [options] [-- extra boidloop run arguments]
#   scripts/classify_series.sh --table OUT_DIR       (print the table of runs already made)
#
#   SERIES            fig1a | fig1b | fig1c | fig1d | fig1e
#   --seeds "1 2 3"   seeds to run for every value (default: 1)
#   --only "1 6 11"   run only these indices i (default: 1..11)
#   --jobs N          runs at a time (default: 2); each run uses --threads 1
#   --t-max T         duration of each run in t_R (default: the config's, 50)
#
# Every run goes to OUT_DIR/iII-sSEED; runs whose summary.json exists are not repeated. The
# binary is $BOIDLOOP, or build/release/boidloop under the repository root.
#
# Columns: the labels of summary.json's analysis.classification (boundary "(m)" for a sprocket,
# ",rot" when it rotates) and its window means: polarization, dispersion, boid and node
# tangential velocity, border (border_fraction, the fraction of boids within border_band of the
# loop), the dominant mode m* >= 2 of the node-average spectrum with a_m* = A_m/A_0 and the
# second largest a_2nd, area/(pi R^2); then, from final_state.csv alone, k_curv, the
# dominant index of the turning-angle series along the loop, and c_curv, its amplitude over the
# mean turning angle 2 pi/N_nodes (above 1 that mode makes the loop locally concave; below about
# 0.5 the loop is smooth and k_curv is noise).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${BOIDLOOP:-$root/build/release/boidloop}"
python=/usr/bin/python3

usage() { sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }

print_table() {
  "$python" - "$1" <<'EOF'
import csv, json, math, os, sys
out = sys.argv[1]

def curvature_peak(path, k_max=40):
    # Dominant index k >= 2 of the Fourier series of the turning angles along the loop (final
    # frame), and its amplitude over the mean turning angle 2 pi / N_nodes (> 1: locally concave).
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        xy = [(float(r["x"]), float(r["y"])) for r in csv.DictReader(f) if r["kind"] == "node"]
    n = len(xy)
    if n < 8:
        return None
    turn = []
    for i in range(n):
        (ax, ay), (bx, by), (cx, cy) = xy[i - 1], xy[i], xy[(i + 1) % n]
        d = math.atan2(cy - by, cx - bx) - math.atan2(by - ay, bx - ax)
        turn.append((d + math.pi) % (2 * math.pi) - math.pi)
    mean = abs(sum(turn) / n)
    best = (0, 0.0)
    for k in range(2, min(k_max, n // 2) + 1):
        re = sum(t * math.cos(2 * math.pi * k * i / n) for i, t in enumerate(turn))
        im = sum(t * math.sin(2 * math.pi * k * i / n) for i, t in enumerate(turn))
        a = 2 * math.hypot(re, im) / n / mean
        if a > best[1]:
            best = (k, a)
    return best

rows = []
for name in sorted(os.listdir(out)):
    path = os.path.join(out, name, "summary.json")
    if not os.path.isfile(path):
        continue
    with open(path) as f:
        s = json.load(f)
    meta = {}
    meta_path = os.path.join(out, name, "series.json")
    if os.path.isfile(meta_path):
        with open(meta_path) as f:
            meta = json.load(f)
    key = meta.get("key")
    c = s["analysis"]["classification"]
    n = c["numbers"]
    a = s["analysis"]["averages"]
    value = s["params"].get(key) if key else None
    boundary = c["boundary"]
    if c["sprocket_m"]:
        boundary += "(%d)" % c["sprocket_m"]
    if c["boundary_rotating"]:
        boundary += ",rot"
    peak = curvature_peak(os.path.join(out, name, "final_state.csv"))
    rows.append([name, "%.4g" % value if value is not None else "-", c["flock"], boundary,
                 "%.3f" % n["polarization"], "%.3f" % n["dispersion"],
                 "%+.3f" % n["boid_tangential"], "%+.3f" % n["node_tangential"],
                 "%.3f" % n["border_fraction"], "%d" % n["dominant_m"],
                 "%.3f" % n["dominant_relative"], "%.3f" % n["second_relative"],
                 "%.3f" % a["area_over_piR2"],
                 "%d" % peak[0] if peak else "-", "%.2f" % peak[1] if peak else "-",
                 c["reason"] or "-"])
head = ["run", "value", "flock", "boundary", "polar", "disp", "boid_tan", "node_tan", "border",
        "m*", "a_m*", "a_2nd", "area/piR2", "k_curv", "c_curv", "reason"]
width = [max(len(r[i]) for r in rows + [head]) for i in range(len(head))]
for r in [head] + rows:
    print("  ".join(x.ljust(w) for x, w in zip(r, width)).rstrip())
EOF
}

[[ $# -ge 2 ]] || usage
if [[ "$1" == "--table" ]]; then
  print_table "$2"
  exit 0
fi

series="$1" out="$2"
shift 2
seeds="1" only="1 2 3 4 5 6 7 8 9 10 11" jobs=2 tmax=""
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --t-max) tmax="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) usage ;;
  esac
done

# Table II / docs/classification.md: key, first value, factor, fixed keys, start.
case "$series" in
  fig1a) key=alpha_bend first=1e-4 factor=1.7 fixed=() start=rotating ;;
  fig1b) key=alpha_bend first=1e-4 factor=1.7 fixed=(d_repel=0.35) start=rotating ;;
  fig1c) key=mass_ratio first=1 factor=1.5 fixed=() start=rotating ;;
  fig1d) key=d_align first=0.01 factor=1.6 fixed=() start=still ;;
  fig1e) key=u_repel first=0.03 factor=1.5 fixed=() start=rotating ;;
  *) usage ;;
esac

[[ -x "$exe" ]] || { echo "no boidloop binary at $exe (set BOIDLOOP)" >&2; exit 2; }
mkdir -p "$out"

run_one() {
  local i="$1" seed="$2"
  local value dir
  value="$("$python" -c "print('%.10g' % ($first * $factor ** ($i - 1)))")"
  dir="$(printf '%s/i%02d-s%s' "$out" "$i" "$seed")"
  [[ -f "$dir/summary.json" ]] && return 0
  local args=(run --quiet --threads 1 --out "$dir" --seed "$seed"
              --set "$key=$value" --set "start=$start")
  for kv in "${fixed[@]}"; do args+=(--set "$kv"); done
  [[ -n "$tmax" ]] && args+=(--t-max "$tmax")
  args+=("${extra[@]}")
  if "$exe" "${args[@]}" >"$dir.log" 2>&1; then
    rm -f "$dir.log"
  else
    echo "run $dir failed; see $dir.log" >&2
  fi
  if [[ -d "$dir" ]]; then
    printf '{"series": "%s", "key": "%s", "i": %d, "seed": %s}\n' \
      "$series" "$key" "$i" "$seed" >"$dir/series.json"
  fi
}

for seed in $seeds; do
  for i in $only; do
    while [[ $(jobs -rp | wc -l) -ge $jobs ]]; do wait -n || true; done
    run_one "$i" "$seed" &
  done
done
wait

print_table "$out"
shopt -s nullglob
failed=("$out"/*.log)
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "${#failed[@]} run(s) failed: ${failed[*]}" >&2
  exit 1
fi
