#!/usr/bin/env bash
# The main job's targets in one run, for bench/RESULTS.md: frame-time p50/p99 of
# config/default.toml and config/stress.toml on 1 and 2 render threads, interleaved and
# repeated so that the machine's drift hits both alike, the 2-thread speedup as a ratio of
# medians from the same run, and the resident-memory growth of a long run at a small size.
# Needs a Release build in build/ (scripts/test.sh makes one). Takes about 5 minutes on the
# 2-core VM; run it with nothing else on the machine.
# Usage: bench/main_job.sh [REPEATS (3)] [LONG_FRAMES (100000)]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
B=./build/app/skylit
repeats="${1:-3}"
long="${2:-100000}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

p() {  # p KEY FILE: a frame_ms figure from summary.json
  python3 -c "import json,sys; print(json.load(open(sys.argv[2]))['frame_ms'][sys.argv[1]])" "$1" "$2"
}

echo "scene,threads,governor,repeat,p50_ms,p99_ms,mean_ms" > "$tmp/runs.csv"
for r in $(seq 1 "$repeats"); do
  for scene in default stress; do
    for t in 1 2; do
      for g in off on; do
        if [ "$scene" = default ] && [ "$g" = on ]; then continue; fi
        flag=""; if [ "$g" = on ]; then flag="--governor --psnr-every 60"; fi
        out="$tmp/$scene-$t-$g-$r"
        # shellcheck disable=SC2086
        $B profile "config/$scene.toml" --threads "$t" $flag --out "$out" > /dev/null 2>&1 || true
        echo "$scene,$t,$g,$r,$(p p50 "$out/profile/summary.json"),$(p p99 "$out/profile/summary.json"),$(p mean "$out/profile/summary.json")" >> "$tmp/runs.csv"
        echo "main_job: $scene threads=$t governor=$g repeat $r done" >&2
      done
    done
  done
done

python3 - "$tmp/runs.csv" <<'EOF'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
med = {}
for key in sorted({(r["scene"], r["threads"], r["governor"]) for r in rows}):
    sel = [r for r in rows if (r["scene"], r["threads"], r["governor"]) == key]
    med[key] = {k: statistics.median(float(r[k]) for r in sel) for k in ("p50_ms", "p99_ms", "mean_ms")}
print("| scene | threads | governor | p50 ms | p99 ms | mean ms |")
print("|---|---:|---|---:|---:|---:|")
for key, m in med.items():
    print(f"| {key[0]} | {key[1]} | {key[2]} | {m['p50_ms']:.2f} | {m['p99_ms']:.2f} | {m['mean_ms']:.2f} |")
print()
for scene in ("default", "stress"):
    one, two = med[(scene, "1", "off")], med[(scene, "2", "off")]
    print(f"{scene}: 2-thread speedup {one['p50_ms'] / two['p50_ms']:.2f}x (p50), "
          f"{one['mean_ms'] / two['mean_ms']:.2f}x (mean), medians of {len(rows) and max(int(r['repeat']) for r in rows)} runs")
EOF

$B run --embedded --set output.width=32 --set output.height=18 --frames "$long" --every 0 --threads 1 \
  --out "$tmp/long" > /dev/null 2>&1
python3 - "$tmp/long/profile/summary.json" "$long" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))["rss_kib"]
print(f"memory: {sys.argv[2]} frames at 32x18: RSS {j['after_warmup']:.0f} KiB after the warm-up, "
      f"{j['after_1000_frames']:.0f} after 1000 frames, {j['end']:.0f} at the end: "
      f"{j['end'] - j['after_warmup']:+.0f} KiB")
EOF
