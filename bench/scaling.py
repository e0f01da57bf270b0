#!/usr/bin/env python3
# Frame time against aircraft count, for bench/RESULTS.md ("Scaling with aircraft count"):
# runs `skylit profile` on config/traffic-100k.toml scaled by --scale-counts to each count,
# with the governor, at 1280x720 on 2 threads, and writes a markdown table (p50, p99, the
# median of each stage, resident memory at the end) to stdout and the plot to
# bench/scaling.svg (or --svg PATH). The scene's nine groups scale to exactly the counts
# 100 .. 100 000 (each group's count times the factor is whole). Needs a Release build in
# build/. Each point is one run of --frames frames (300 unless told); on the shared 2-core
# VM a point at 100 000 aircraft takes about a minute.
# Usage: bench/scaling.py [--frames N] [--counts 100,300,...] [--svg PATH] [--binary PATH]
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = "config/traffic-100k.toml"
FULL = 100000  # the scene's aircraft at --scale-counts 1
STAGES = [  # (frames.csv column, label)
    ("scene_ms", "scene"),
    ("governor_ms", "governor"),
    ("render_objects_ms", "objects"),
    ("render_geometry_ms", "geometry"),
    ("render_tiles_ms", "tiles"),
]


def run_point(binary, count, frames, tmp):
    out = os.path.join(tmp, str(count))
    cmd = [binary, "profile", SCENE, "--governor", "--threads", "2", "--psnr-every", "0",
           "--frames", str(frames), "--scale-counts", repr(count / FULL), "--out", out]
    # exit 3 is a p99 over the budget: a result, not a failure
    r = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode not in (0, 3):
        sys.exit(f"scaling.py: {' '.join(cmd)} failed ({r.returncode}): {r.stderr}")
    summary = json.load(open(os.path.join(out, "profile", "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(out, "profile", "frames.csv"))))
    stages = {c: statistics.median(float(x[c]) for x in rows) for c, _ in STAGES}
    drawn = statistics.median(float(x["objects_drawn"]) for x in rows)
    return {"count": count, "p50": summary["frame_ms"]["p50"], "p99": summary["frame_ms"]["p99"],
            "stages": stages, "drawn": drawn, "rss_mib": summary["rss_kib"]["end"] / 1024.0}


def table(points):
    head = "| aircraft | drawn | p50 ms | p99 ms | " + " | ".join(l + " ms" for _, l in STAGES) + " | RSS MiB |"
    lines = [head, "|" + "---:|" * (len(STAGES) + 5)]
    for p in points:
        st = " | ".join(f"{p['stages'][c]:.2f}" for c, _ in STAGES)
        lines.append(f"| {p['count']:,} | {p['drawn']:.0f} | {p['p50']:.2f} | {p['p99']:.2f} | {st} | "
                     f"{p['rss_mib']:.0f} |".replace(",", " "))
    return "\n".join(lines)


def svg(points, budget_ms=16.7):
    # Log-log axes: cost that grows in proportion to the count is a line of slope 1.
    import math
    w, h, left, right, top, bottom = 720, 420, 70, 150, 30, 50
    xs = [math.log10(p["count"]) for p in points]
    ys = [v for p in points for v in [p["p50"], p["p99"]] + list(p["stages"].values()) if v > 0]
    x0, x1 = math.floor(min(xs)), math.ceil(max(xs))
    y0, y1 = math.floor(math.log10(min(ys + [budget_ms]))), math.ceil(math.log10(max(ys + [budget_ms])))

    def px(v):
        return left + (math.log10(v) - x0) / (x1 - x0) * (w - left - right)

    def py(v):
        return h - bottom - (math.log10(max(v, 10 ** y0)) - y0) / (y1 - y0) * (h - top - bottom)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" '
           f'font-size="12"><rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{left}" y="18">frame time against aircraft count (traffic-100k, governor, 1280x720, '
           f'2 threads)</text>']
    for e in range(x0, x1 + 1):
        x = px(10 ** e)
        out.append(f'<line x1="{x:.1f}" y1="{top}" x2="{x:.1f}" y2="{h - bottom}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{h - bottom + 16}" text-anchor="middle">{10 ** e:g}</text>')
    for e in range(y0, y1 + 1):
        y = py(10 ** e)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{w - right}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end">{10 ** e:g} ms</text>')
    out.append(f'<text x="{(left + w - right) / 2}" y="{h - 12}" text-anchor="middle">aircraft</text>')
    yb = py(budget_ms)
    out.append(f'<line x1="{left}" y1="{yb:.1f}" x2="{w - right}" y2="{yb:.1f}" stroke="#c00" '
               f'stroke-dasharray="4 3"/><text x="{w - right + 6}" y="{yb + 4:.1f}" fill="#c00">budget</text>')
    series = [("p99", lambda p: p["p99"], "#000", "2.5"), ("p50", lambda p: p["p50"], "#555", "2")]
    colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b"]
    series += [(l, (lambda c: lambda p: p["stages"][c])(c), colours[i], "1.2") for i, (c, l) in enumerate(STAGES)]
    for k, (name, f, colour, width) in enumerate(series):
        pts = " ".join(f"{px(p['count']):.1f},{py(f(p)):.1f}" for p in points)
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="{width}"/>')
        ly = top + 14 + 16 * k
        out.append(f'<line x1="{w - right + 8}" y1="{ly}" x2="{w - right + 28}" y2="{ly}" stroke="{colour}" '
                   f'stroke-width="{width}"/><text x="{w - right + 32}" y="{ly + 4}">{name}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--counts", default="100,300,1000,3000,10000,30000,100000")
    ap.add_argument("--svg", default=os.path.join(ROOT, "bench", "scaling.svg"))
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "app", "skylit"))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        points = [run_point(a.binary, int(c), a.frames, tmp) for c in a.counts.split(",")]
    with open(a.svg, "w") as f:
        f.write(svg(points))
    print(table(points))


if __name__ == "__main__":
    main()
