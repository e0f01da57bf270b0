#!/usr/bin/env bash
# Builds the fuzz targets with clang (libFuzzer + ASan + UBSan, UBSan fatal) and runs each
# for a short fixed time, seeded with the real recordings, the repository's meshes
# (models/, tests/data/meshes/, plus binary PLY, OFF and STL made here) and scene files
# (config/*.toml, some with --set overrides in front). CI calls it as is (30 s per
# target); a longer run is FUZZ_SECONDS=3600 tests/fuzz/run.sh, or one target by name:
# tests/fuzz/run.sh igc. Crashes are written to build-fuzz/artifacts/ and fail the script.
# The mutation seed is fixed (FUZZ_SEED, default 1) so a run can be repeated.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
mit="$root/tests/data/trajectories"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-30}"
jobs="${FUZZ_JOBS:-2}"
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(acmi acmi_zip igc gpx csv detect net_fdm cigi mesh_obj mesh_off mesh_ply mesh_stl scene)

cmake -S "$here" -B "$build" -DSKYLIT_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="${CXX_FUZZ:-clang++}" >/dev/null
cmake --build "$build" -j"$jobs" --target $(printf 'fuzz_%s ' "${targets[@]}")

# Seeds: the real files; big ones are cut to their first lines (libFuzzer mutates small
# inputs faster), and a small zip is made from the F-14 recording.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{acmi,acmi_zip,igc,gpx,csv,detect,net_fdm,cigi,mesh_obj,mesh_off,mesh_ply,mesh_stl,scene}
head -c 60000 "$mit/acmi/simple-acmi.txt.acmi" > "$seeds/acmi/f14-head.acmi"
cp "$mit"/igc/* "$seeds/igc/"
head -c 20000 "$mit/synthetic/g1000_synthetic_gpx.gpx" > "$seeds/gpx/g1000.gpx"
python3 - "$seeds/acmi/f14-head.acmi" "$seeds/acmi_zip/f14-head.zip.acmi" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[2], "w", zipfile.ZIP_DEFLATED) as z:
    z.write(sys.argv[1], "f14-head.txt.acmi")
PY
# CSV seeds carry the map selector byte (0 project, 1 JSBSim, 2 G1000, 3 OpenSky).
{ printf '\x00'; printf 't_utc,lat_deg,lon_deg,h_m,heading_deg,pitch_deg,roll_deg\n2020-01-01T00:00:00Z,1,2,3,4,5,6\n2020-01-01T00:00:01Z,1.1,2,3,4,5,6\n'; } > "$seeds/csv/project.csv"
{ printf '\x01'; head -c 20000 "$mit/synthetic/jsbsim_orbit_synthetic.csv"; } > "$seeds/csv/jsbsim.csv"
{ printf '\x02'; head -c 20000 "$mit/synthetic/g1000_synthetic.csv"; } > "$seeds/csv/g1000.csv"
{ printf '\x03'; cat "$mit/synthetic/opensky_states_synthetic.csv"; } > "$seeds/csv/opensky.csv"
cp "$seeds"/acmi/* "$seeds"/acmi_zip/* "$seeds"/igc/0026.igc "$seeds/detect/"
# Native-FDM seed: three valid v24 packets of a moving aircraft, each behind its 2-byte length.
python3 - "$seeds/net_fdm/three-packets.bin" <<'PY'
import struct, sys
out = b""
for k in range(3):
    head = struct.pack(">II3d", 24, 0, 0.13 + k * 1e-6, 0.82, 1500.0)
    floats = struct.pack(">22f", *([0.0, 0.1, 0.05, 4.0] + [0.0] * 7 + [300.0, 0.0, 0.0] + [0.0] * 8))
    rest = bytes(408 - len(head) - len(floats))
    pkt = head + floats + rest
    out += struct.pack(">H", len(pkt)) + pkt
open(sys.argv[1], "wb").write(out)
PY
# CIGI seeds, each datagram behind its 2-byte length: host frames of IG Control, Entity
# Control (one attached), Rate, Celestial Sphere, Atmosphere, View Control and Definition,
# and an unsupported Component Control, in both byte orders; and a Start of Frame.
python3 - "$seeds/cigi" <<'PY'
import struct, sys
d = sys.argv[1]
def frame(e, n, mode=1):
    out = struct.pack(e + "BBBbBBH4I", 1, 24, 3, 0, (3 << 4) | 0x04 | mode, 0, 0x8000, n, n * 1667, n - 1, 0)
    out += struct.pack(e + "BBHBBBBHH3f3d", 2, 48, 0, 0x01, 0, 255, 0, 1, 0, 0.5, 2.0, 90.0,
                       47.0 + n * 1e-5, 8.0, 1000.0)
    out += struct.pack(e + "BBHBBBBHH3f3d", 2, 48, 5, 0x05, 0, 255, 0, 2, 0, 0, 0, 0, 10.0, 0.0, 1.0)
    out += struct.pack(e + "BBHBBH6f", 8, 32, 0, 0, 0, 0, 100.0, 0, 0, 0, 0, 1.0)
    out += struct.pack(e + "BBBBBBHIf", 9, 16, 12, 30, 0x13, 0, 0, 6212024, 50.0)
    out += struct.pack(e + "BBBB6fI", 10, 32, 1, 40, 15.0, 9000.0, 5.0, 0.0, 270.0, 1013.0, 0)
    out += struct.pack(e + "BBHBBH6f", 16, 32, 1, 0, 0x3F, 0, 0, 0, -1.0, 0, 0, 0)
    out += struct.pack(e + "BBHBBBB6f", 21, 32, 1, 0, 0x3F, 0, 0, 0.5, 20000.0, -30.0, 30.0, 20.0, -20.0)
    out += struct.pack(e + "BB30x", 4, 32)
    return out
for e, name in ((">", "big"), ("<", "little")):
    blob = b"".join(struct.pack(">H", len(f)) + f for f in (frame(e, 1), frame(e, 2), frame(e, 3, 0)))
    open("%s/frames-%s.bin" % (d, name), "wb").write(blob)
open(d + "/start-of-frame.bin", "wb").write(struct.pack(">BBBbBBH4I", 101, 24, 3, 0, 0x35, 0, 0x8000, 7, 99, 6, 0))
PY
# Mesh seeds: every mesh in the repository by format (big models cut to their first
# 60 kB, which keeps their vertex records), and binary PLY, OFF and STL of a tetrahedron.
meshes="$root/tests/data/meshes"
for m in "$root"/models/*.obj "$meshes"/*.obj; do head -c 60000 "$m" > "$seeds/mesh_obj/$(basename "$m")"; done
cp "$meshes"/*.off "$seeds/mesh_off/"
cp "$meshes"/*.ply "$seeds/mesh_ply/"
cp "$meshes"/*.stl "$seeds/mesh_stl/"
python3 - "$seeds" <<'PY'
import struct, sys
d = sys.argv[1]
v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
for fmt, end in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
    head = ("ply\nformat %s 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n" % fmt)
    body = b"".join(struct.pack(end + "3f", *p) for p in v)
    body += b"".join(struct.pack(end + "B3i", 3, *t) for t in f)
    open("%s/mesh_ply/tetra-%s.ply" % (d, fmt), "wb").write(head.encode() + body)
off = b"OFF BINARY\n" + struct.pack("<3I", 4, 4, 0)
off += b"".join(struct.pack("<3f", *p) for p in v) + b"".join(struct.pack("<4I", 3, *t) for t in f)
open(d + "/mesh_off/tetra-binary.off", "wb").write(off)
open(d + "/mesh_off/tetra-normals.off", "w").write(
    "NOFF\n4 4 0\n" + "".join("%d %d %d 0 0 1\n" % p for p in v) + "".join("3 %d %d %d\n" % t for t in f))
stl = b"tetra".ljust(80, b" ") + struct.pack("<I", len(f))
for t in f:
    stl += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v[i]) for i in t) + b"\0\0"
open(d + "/mesh_stl/tetra-binary.stl", "wb").write(stl)
PY
# Scene seeds: the shipped scenes, alone and behind --set lines (the fuzzer's split).
cp "$root"/config/*.toml "$seeds/scene/"
{ printf -- '--set output.frames=2\n--set objects.0.count=3\n--set camera.mode=orbit\n'; cat "$root/config/default.toml"; } > "$seeds/scene/default-set.toml"
{ printf -- '--set time.rate=10\n--set sky.day=[0.1, 0.2, 0.3]\n'; cat "$root/config/formation.toml"; } > "$seeds/scene/formation-set.toml"

mkdir -p "$build/artifacts" "$build/corpus"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  echo "== fuzz_$t for ${seconds}s"
  # OpenMesh prints a line to stderr for each odd face ("complex vertex"), megabytes a
  # minute under the mesh fuzzers; the target's stderr is closed for them (libFuzzer's own
  # output and crash reports still come through).
  quiet=()
  case "$t" in mesh_*) quiet=(-close_fd_mask=2) ;; esac
  if ! "$build/fuzz_$t" "$corpus" "$seeds/$t" -max_total_time="$seconds" -max_len=65536 \
      -rss_limit_mb=2048 -timeout=10 -seed="${FUZZ_SEED:-1}" -artifact_prefix="$build/artifacts/$t-" -print_final_stats=1 \
      "${quiet[@]}" 2> "$build/fuzz_$t.log"; then
    echo "fuzz_$t FAILED; see $build/fuzz_$t.log"
    tail -40 "$build/fuzz_$t.log"
    status=1
  else
    grep -aE "stat::number_of_executed_units|cov:" "$build/fuzz_$t.log" | tail -2
  fi
done
exit $status
