#!/usr/bin/env python3
"""Writes skylit's hostile corpus into a folder: small files (and a few large generated
ones) that once crashed, hung, wrapped or exhausted skylit, one per class of fault, and
cases.tsv, one case a line: name, the exit codes expected ("0|2"; 3 where `profile` may
miss its budget), a token the output must hold (the location: the file's name and line, or
the --set option), then the arguments after `skylit`, tab-separated, with {dir} standing
for the folder and {src} for the repository root. tests/app/test_hostile_corpus.cpp runs each case under a 2 GiB address
space limit and a 20 s timeout. Usage: make_corpus.py OUT_DIR"""
import os
import sys
import zlib
import zipfile

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
cases = []


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(out, name), mode) as f:
        f.write(data)
    return "{dir}/" + name


def case(name, expect, token, *args):
    cases.append("\t".join([name, str(expect), token] + list(args)))


ACMI = "FileType=text/acmi/tacview\nFileVersion=2.2\n"

# --- recordings (skylit trajectory info FILE)
f = write("jsbsim-time-1e10.csv",
          "Time,Latitude Geodetic (deg),Longitude (deg),Altitude ASL (ft)\n"
          "0,47,8,3000\n1,47,8.00001,3000\n9.99e9,47,8.00002,3000\n2,47,8.00003,3000\n")
case("jsbsim-time-1e10", 0, '"invalid_fix": 1', "trajectory", "info", f)

lines = ["AXXX"]
for _ in range(110_000):  # no HFDTE: relative time, 110 000 midnight rollovers
    lines += ["B2359504600000N00700000EA0100001000", "B0000104600000N00700000EA0100001000"]
f = write("igc-rollovers.igc", "\n".join(lines) + "\n")
case("igc-rollovers", 0, "outside 1800..2100", "trajectory", "info", f)

f = write("acmi-1800.txt.acmi", ACMI + "0,ReferenceTime=1800-01-01T00:00:00Z\n"
          "#-3000000000\n1,T=1|2|300\n#10\n1,T=1|2|300\n#11\n1,T=1.0001|2|300\n")
case("acmi-1800", 0, '"invalid_fix": 1', "trajectory", "info", f)

f = write("acmi-heights.txt.acmi", ACMI + "0,ReferenceTime=2020-01-01T00:00:00Z\n"
          "#0\n1,T=1|2|300\n#1\n1,T=1.0001|2|1e308\n#2\n1,T=1.0002|2|-1e308\n#3\n1,T=1.0003|2|310\n")
case("acmi-heights", 0, '"invalid_fix": 2', "trajectory", "info", f)

f = write("gpx-inf.gpx",
          '<gpx version="1.1"><trk><trkseg>'
          '<trkpt lat="10" lon="20.0001"><ele>1.7e308</ele><time>2020-01-01T00:00:00Z</time>'
          '<geoidheight>1.7e308</geoidheight></trkpt>'
          '<trkpt lat="10" lon="20"><ele>100</ele><time>2020-01-01T00:00:01Z</time></trkpt>'
          '<trkpt lat="10" lon="20.0002"><ele>101</ele><time>2020-01-01T00:00:02Z</time></trkpt>'
          '</trkseg></trk></gpx>\n')
case("gpx-inf", 0, '"invalid_fix": 1', "trajectory", "info", f)

lines = ["AXXX", "HFDTE010120", "B1000004600000N00700000EA0100001000"]
for k in range(1, 400_001):  # 400 000 fixes of validity V, one a second
    s = (36000 + k) % 86400
    lines.append("B%02d%02d%02d4600000N00700000EV0100001000" % (s // 3600, s // 60 % 60, s % 60))
f = write("igc-400k-v.igc", "\n".join(lines) + "\n")
case("igc-400k-v", 0, '"flagged": 400000', "trajectory", "info", f)

# A zip bomb: 300 MiB of newlines inflate from about 300 kB, past the 256 MiB cap.
text = (ACMI + "0,ReferenceTime=2020-01-01T00:00:00Z\n").encode() + b"\n" * (300 << 20)
with zipfile.ZipFile(os.path.join(out, "bomb.zip.acmi"), "w", zipfile.ZIP_DEFLATED, compresslevel=9) as z:
    z.writestr("bomb.txt.acmi", text)
del text
case("acmi-zip-bomb", 2, "kMaxAcmiInflatedBytes", "trajectory", "info", "{dir}/bomb.zip.acmi")

objs = [ACMI + "0,ReferenceTime=2020-01-01T00:00:00Z\n#0\n"]
objs += ["%x,T=1|2|300\n" % k for k in range(1, 100_002)]
f = write("acmi-100001-objects.txt.acmi", "".join(objs))
case("acmi-too-many-objects", 2, "acmi-100001-objects.txt.acmi:100005", "trajectory", "info", f)

case("recording-dev-zero", 2, "/dev/zero: is a character device", "trajectory", "info", "/dev/zero")
case("recording-directory", 2, "is a directory", "trajectory", "info", "{dir}")
f = write("escape\x1b[31m.acmi", "FileType=\x1b]0;owned\x07\x1b[2J\n")
case("recording-escape-bytes", 2, "escape\\x1B[31m.acmi", "trajectory", "info", f)
f = write("ref-time-1e300.csv", "t_utc,lat_deg,lon_deg,h_m\n2020-01-01T00:00:00Z,1,2,3\n")
case("sample-rate-absurd", 2, "--rate", "trajectory", "sample", f, "--rate", "1e300")
case("sample-times-dev-zero", 2, "/dev/zero: is a character device", "trajectory", "sample", f, "--times", "/dev/zero")
case("sun-csv-dev-zero", 2, "/dev/zero: is a character device", "sun", "--csv", "/dev/zero", "--out", "{dir}/sun.csv")

# --- meshes (loaded as the default scene's first model)
def mesh_case(name, fname, data, token):
    f = write(fname, data)
    case(name, 2, token, "profile", "{src}/config/default.toml", "--frames", "1", "--out",
         "{dir}/out", "--set", "objects.0.model=" + f)

mesh_case("off-counts-past-the-file", "counts.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n",
          "counts.off")
mesh_case("off-face-corners-past-the-file", "corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n",
          "corners.off")
mesh_case("ply-4e9-vertices", "huge.ply",
          "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
          "huge.ply")
mesh_case("ply-binary-counts", "bin.ply",
          b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          b"property float z\nelement face 2000000000\nproperty list uchar int vertex_indices\nend_header\n"
          + bytes(36), "bin.ply")
corners = 200_000
obj = ["v %f %f 0" % (__import__("math").cos(6.283185307 * k / corners), __import__("math").sin(6.283185307 * k / corners))
       for k in range(corners)]
obj.append("f " + " ".join(str(k + 1) for k in range(corners)))
f = write("ring-200k.obj", "\n".join(obj) + "\n")
# It loads; `profile` then exits 3 if its one frame misses the 60 Hz budget (it does under
# the sanitizers), a documented outcome, not a fault.
cases.append("\t".join(["obj-200k-corner-polygon", "0|2|3", "", "profile", "{src}/config/default.toml",
                        "--frames", "1", "--out", "{dir}/out", "--set", "objects.0.model=" + f]))
case("mesh-dev-zero", 2, "/dev/zero", "profile", "{src}/config/default.toml", "--frames", "1", "--out",
     "{dir}/out", "--set", "objects.0.model=/dev/zero")
# Faces that exist but have no area: the mesh loads or is refused, and the governor's LOD
# chain, built from it, must not meet an empty triangle list.
f = write("collinear.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n")
cases.append("\t".join(["mesh-collinear-governor", "0|2|3", "", "profile", "{src}/config/default.toml",
                        "--frames", "2", "--governor", "--out", "{dir}/out", "--set", "objects.0.model=" + f]))
mesh_case("mesh-escape-bytes", "esc.off", "OFF\n\x1b[2J\x1b]0;owned\x07\n", "esc.off")

# --- scene files and --set
f = write("deep.toml", "a" + ".a" * 300_000 + " = 1\n")
case("toml-deep-dotted-key", 2, "deep.toml:1", "profile", f, "--frames", "1", "--out", "{dir}/out")
f = write("deep-array.toml", "x = " + "[" * 200_000 + "]" * 200_000 + "\n")
case("toml-deep-array", 2, "deep-array.toml:1", "profile", f, "--frames", "1", "--out", "{dir}/out")
f = write("deep-inline.toml", "x = " + "{a=" * 100_000 + "1" + "}" * 100_000 + "\n")
case("toml-deep-inline-table", 2, "deep-inline.toml:1", "profile", f, "--frames", "1", "--out", "{dir}/out")
case("set-index-overflow", 2, "--set", "profile", "{src}/config/default.toml", "--frames", "1", "--out",
     "{dir}/out", "--set", "objects.99999999999999999999.count=2")
case("set-frame-rate-tiny", 2, "--set", "profile", "{src}/config/default.toml", "--frames", "1", "--out",
     "{dir}/out", "--set", "output.frame_rate_hz=1e-10")
case("set-count-huge", 2, "--set", "profile", "{src}/config/default.toml", "--frames", "1", "--out",
     "{dir}/out", "--set", "objects.0.count=100000000000")
case("frames-past-2100", 2, "--frames", "profile", "{src}/config/default.toml", "--frames",
     "0:999999999999999", "--out", "{dir}/out")
# Quadratic name searches once: a 100 000-character unknown material name against a
# defined one (did-you-mean), and an 8 MB camera target against 20 000 objects.
f = write("long-material.toml", "[origin]\nlat_deg = 0\nlon_deg = 0\n[materials." + "a" * 100_000 +
          "]\ndiffuse = 0.5\n[[objects]]\nmodel = \"{src}/models/gear.obj\"\nmaterial = \"" + "b" * 100_000 +
          "\"\nmotion = { type = \"static\", lat_deg = 0, lon_deg = 0 }\n")
case("scene-long-unknown-material", 2, "long-material.toml", "profile", f, "--frames", "1", "--out", "{dir}/out")
f = write("long-target.toml", "[origin]\nlat_deg = 0\nlon_deg = 0\n" +
          "[[objects]]\nmodel = \"{src}/models/gear.obj\"\nmotion = { type = \"static\", lat_deg = 0, lon_deg = 0 }\n" * 20_000 +
          "[camera]\ntarget = \"" + "t" * 8_000_000 + "\"\n")
case("scene-long-camera-target", 2, "long-target.toml", "profile", f, "--frames", "1", "--out", "{dir}/out")
case("scene-dev-zero", 2, "/dev/zero", "profile", "/dev/zero", "--frames", "1", "--out", "{dir}/out")

with open(os.path.join(out, "cases.tsv"), "w") as f:
    f.write("\n".join(cases) + "\n")
print("hostile corpus: %d cases in %s" % (len(cases), out))
