#!/usr/bin/env bash
# Makes the gallery of docs/gallery.md: one 640x360 frame of each shipped scene at noon, at a
# low sun (about 5 degrees up) and at night (the sun well below -12 degrees), rendered by
# `skylit run` with the scene's start time overridden, and copied to
# docs/gallery/<scene>-<noon|low|night>.png (and replay-acmi-recorded.png, the recording at
# its own time). The UTC times were picked with `skylit sun` at
# each scene's origin on the scene's own date (solar noon, the morning or evening crossing
# of 5 degrees, solar midnight); the frame is a few seconds in, when the scene's subject is
# in view. It prints the sun's geometric elevation at each frame's own instant (the figure
# docs/gallery.md quotes). Rerunning it makes the same files again: each shot renders into a
# fresh folder under the work folder and its PNG replaces the gallery's copy.
set -euo pipefail

usage() {
    cat <<'EOF'
Usage: scripts/gallery.sh [--bin PATH] [--work DIR] [--threads T] [--only SCENE]

Renders each shipped scene (config/<scene>.toml) at noon, low sun and night, 640x360, with
`skylit run CONFIG --frames F:F --every 1 --set time.start_utc=... --set output.width=640
--set output.height=360 --out DIR`, and copies each frame to docs/gallery/<scene>-<slot>.png.

  --bin PATH     the skylit binary (default: build/app/skylit; build it with
                 cmake --build build --target skylit)
  --work DIR     scratch folder for the runs' outputs (default: out/gallery)
  --threads T    render threads (default 0: all cores; the frames do not depend on it)
  --only SCENE   make only this scene's images (default, formation, replay-acmi, stress,
                 traffic-100k)
  -h, --help     this text

replay-acmi plays its recording at the recording's own UTC time; for the gallery it is
played with objects.0.motion.align_to_scene_start=true, so that the recording's first
instant falls at the chosen start time and the sun is moved with it (the aircraft fly the
same paths). Its fourth image, replay-acmi-recorded.png, is the scene as shipped, at the
recording's own time. All 16 shots take a few seconds on 2 cores.
EOF
}

root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

bin="build/app/skylit"
work="out/gallery"
threads=0
only=""
while [[ $# -gt 0 ]]; do
    case "$1" in
    -h | --help)
        usage
        exit 0
        ;;
    --bin | --work | --threads | --only)
        if [[ $# -lt 2 ]]; then
            echo "gallery.sh: error: $1 needs a value (see --help)" >&2
            exit 2
        fi
        case "$1" in
        --bin) bin="$2" ;;
        --work) work="$2" ;;
        --threads) threads="$2" ;;
        --only) only="$2" ;;
        esac
        shift 2
        ;;
    *)
        echo "gallery.sh: error: unknown argument '$1' (see --help)" >&2
        exit 2
        ;;
    esac
done

if [[ ! -x "$bin" ]]; then
    echo "gallery.sh: error: no skylit binary at '$bin'; build it first:" >&2
    echo "  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --target skylit" >&2
    echo "  (or name another with --bin PATH)" >&2
    exit 1
fi

# scene slot start_utc frame: the frame is a multiple of 60 (every shipped scene runs at
# output.frame_rate_hz = 60, so frame F is F/60 s after the start).
# Kept in one table so that docs/gallery.md can be checked against it.
shots=(
    "default noon 2024-06-21T11:30:00Z 240"
    "default low 2024-06-21T04:14:00Z 240"
    "default night 2024-06-21T23:30:00Z 240"
    "formation noon 2024-09-22T11:56:00Z 240"
    "formation low 2024-09-22T17:24:00Z 240"
    "formation night 2024-09-22T23:57:00Z 240"
    "replay-acmi noon 1990-05-01T09:27:00Z 300"
    "replay-acmi low 1990-05-01T02:56:00Z 300"
    "replay-acmi night 1990-05-01T21:27:00Z 300"
    "replay-acmi recorded 1990-05-01T06:00:01Z 240"
    "stress noon 2024-12-21T19:46:00Z 240"
    "stress low 2024-12-21T15:26:00Z 240"
    "stress night 2024-12-21T07:46:00Z 240"
    "traffic-100k noon 2024-06-21T11:28:00Z 120"
    "traffic-100k low 2024-06-21T04:01:00Z 120"
    "traffic-100k night 2024-06-21T23:28:00Z 120"
)

if [[ -n "$only" && ! -f "config/$only.toml" ]]; then
    echo "gallery.sh: error: --only '$only': no config/$only.toml" >&2
    exit 2
fi

# The sun's geometric elevation (degrees) at the scene's origin at an instant, by skylit sun.
origin_value() { # scene key
    sed -n '/^\[origin\]/,/^\[/p' "config/$1.toml" | sed -n "s/^$2 *= *\([-0-9.]*\).*/\1/p" | head -n 1
}
sun_elevation() { # scene utc
    local lat lon height
    lat="$(origin_value "$1" lat_deg)"
    lon="$(origin_value "$1" lon_deg)"
    height="$(origin_value "$1" height_m)"
    "$bin" sun --lat "$lat" --lon "$lon" --height "${height:-0}" --utc "$2" |
        awk '$1 == "elevation_deg" { printf "%.2f", $2 }'
}

mkdir -p docs/gallery "$work"
total=0
for shot in "${shots[@]}"; do
    read -r scene _ _ _ <<<"$shot"
    [[ -z "$only" || "$scene" == "$only" ]] && total=$((total + 1))
done

n=0
for shot in "${shots[@]}"; do
    read -r scene slot utc frame <<<"$shot"
    [[ -z "$only" || "$scene" == "$only" ]] || continue
    n=$((n + 1))
    extra=()
    if [[ "$scene" == "replay-acmi" && "$slot" != "recorded" ]]; then
        extra=(--set objects.0.motion.align_to_scene_start=true)
    fi
    at="$(date -u -d "@$(($(date -u -d "$utc" +%s) + frame / 60))" +%Y-%m-%dT%H:%M:%SZ)"
    elevation="$(sun_elevation "$scene" "$at")"
    dir="$work/$scene-$slot"
    printf '[%2d/%d] %-12s %-5s start %s frame %4d (%s, sun %s deg) ... ' \
        "$n" "$total" "$scene" "$slot" "$utc" "$frame" "$at" "$elevation"
    rm -rf "$dir"
    start=$SECONDS
    if ! "$bin" run "config/$scene.toml" --frames "$frame:$frame" --every 1 --threads "$threads" \
        --set "time.start_utc=$utc" --set output.width=640 --set output.height=360 \
        "${extra[@]}" --out "$dir" >"$dir.log" 2>&1; then
        echo "failed"
        echo "gallery.sh: error: skylit run failed for $scene $slot; its output is in $dir.log:" >&2
        tail -n 20 "$dir.log" >&2
        exit 1
    fi
    png="$dir/frames/$(printf 'frame_%06d.png' "$frame")"
    if [[ ! -f "$png" ]]; then
        echo "failed"
        echo "gallery.sh: error: skylit run wrote no $png" >&2
        exit 1
    fi
    cp "$png" "docs/gallery/$scene-$slot.png"
    echo "docs/gallery/$scene-$slot.png ($(($(stat -c %s "$png") / 1024)) KiB, $((SECONDS - start)) s)"
done

echo "gallery: $(du -ch docs/gallery/*.png | tail -n 1 | cut -f 1) in docs/gallery/"
