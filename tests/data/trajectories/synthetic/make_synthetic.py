#!/usr/bin/env python3
"""Writes the synthetic recordings in this folder that stand in for third-party files
whose licence (GPL-2.0 for GPSBabel's G1000 reference files, LGPL-2.1 for JSBSim's check
cases) keeps them out of the repository. Each file is made up here, from a small
kinematic model, and carries the layout quirks the loaders must handle in the real
formats (tests/sim/test_trajectory_files.cpp lists them). Every file says SYNTHETIC in
its first lines. Deterministic: running it again writes the same bytes.

    python3 tests/data/trajectories/synthetic/make_synthetic.py

Files written:
  g1000_synthetic.csv         Garmin G1000 data log: two '#' lines and a units line before the
                              header, cells padded after each comma, local date/time with a
                              UTCOfst column (-06:00), magnetic HDG plus MagVar, three altitudes
                              (AltB, AltMSL, AltGPS on the ellipsoid), attitude empty in the
                              first 3 rows, missing seconds, empty cells, no final newline.
  g1000_synthetic_gpx.gpx     the same flight as GPSBabel writes it from the log: GPX 1.0,
                              placeholder file <time> of 1970, <ele> = AltB in metres, and the
                              local time written with a 'Z' as if it were UTC.
  jsbsim_c172_synthetic.csv   JSBSim output of a take-off: ", " separators, padded numbers, units
                              in the column names, 10 s steps, geocentric 'Latitude (deg)' only.
  jsbsim_orbit_synthetic.csv  JSBSim output of a tumbling ball in a low orbit: 1000 s steps, the
                              longitude crossing the antimeridian twice, both 'Latitude (deg)'
                              (geocentric) and 'Latitude Geodetic (deg)'.
"""

import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
FT = 0.3048
A = 6378137.0
F = 1.0 / 298.257223563
B = A * (1.0 - F)
E2 = F * (2.0 - F)


def write(name, text):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write(text)


def geodetic_from_ecef(x, y, z):
    """Latitude (deg) and height (m) from ECEF, by fixed-point iteration (converges to far
    below 1e-9 deg in a few steps at any height above a few km below the surface)."""
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1.0 - E2))
    h = 0.0
    for _ in range(20):
        n = A / math.sqrt(1.0 - E2 * math.sin(lat) ** 2)
        h = p / math.cos(lat) - n
        lat = math.atan2(z, p * (1.0 - E2 * n / (n + h)))
    return math.degrees(lat), h


def jsbsim_sea_level_radius(lat_gc_deg):
    """JSBSim's 'Altitude ASL' is the radius minus this (the ellipsoid's radius at that
    geocentric latitude)."""
    c, s = math.cos(math.radians(lat_gc_deg)), math.sin(math.radians(lat_gc_deg))
    return A * B / math.sqrt(B * B * c * c + A * A * s * s)


def offset_deg(lat_deg, north_m, east_m):
    """Small displacement on the sphere of the mean radius (good to centimetres over the
    few kilometres of a taxi and climb-out)."""
    r = 6371000.0
    return math.degrees(north_m / r), math.degrees(east_m / (r * math.cos(math.radians(lat_deg))))


# ---------------------------------------------------------------- Garmin G1000 log + GPX

G1000_COLUMNS = [
    # (name, unit, width)
    ("Lcl Date", "yyy-mm-dd", 10), ("Lcl Time", "hh:mm:ss", 9), ("UTCOfst", "hh:mm", 8),
    ("AtvWpt", "ident", 7), ("Latitude", "degrees", 13), ("Longitude", "degrees", 13),
    ("AltB", "ft Baro", 8), ("BaroA", "inch", 6), ("AltMSL", "ft msl", 8), ("OAT", "deg C", 6),
    ("IAS", "kt", 7), ("GndSpd", "kt", 7), ("VSpd", "fpm", 8), ("Pitch", "deg", 7),
    ("Roll", "deg", 7), ("LatAc", "G", 7), ("NormAc", "G", 7), ("HDG", "deg", 6),
    ("TRK", "deg", 6), ("volt1", "volts", 6), ("E1 RPM", "rpm", 7), ("AltGPS", "ft wgs", 8),
    ("TAS", "kt", 4), ("HSIS", "enum", 5), ("WndSpd", "kt", 7), ("WndDr", "deg", 6),
    ("MagVar", "deg", 7), ("GPSfix", "enum", 7),
]
G1000_START_LAT, G1000_START_LON = 40.2171326, -111.7177124
G1000_FIELD_MSL_FT = 4503.9
G1000_MAGVAR_DEG = 11.7  # east: true = magnetic + MagVar
G1000_GEOID_FT = -56.0   # AltGPS (ellipsoid) = AltMSL + this
G1000_BARO_FT = 13.9     # AltB = AltMSL + this (altimeter setting error)
G1000_SECONDS = 445      # 0..444 s after 16:50:22 local
G1000_MISSING = (120, 251, 377)  # seconds with no row: 2 s steps in a 1 Hz log
G1000_HDG_ROW_S = 96     # the row pinned by the test: taxiing with HDG 359.2
G1000_UTC_OFFSET_H = -6  # MDT


def g1000_state(t):
    """(north m, east m, msl ft, gs kt, vs fpm, pitch, roll, true heading) at t seconds:
    taxi on a taxiway at 10.9° true, a right turn onto a 150° runway, the take-off roll,
    rotation and a climbing left turn. Piecewise, continuous in position."""
    kt = 1852.0 / 3600.0
    taxi_hdg = 359.2 + G1000_MAGVAR_DEG - 360.0
    if t < 6:
        return (0.0, 0.0, G1000_FIELD_MSL_FT, 0.0, 0.0, 1.6, -1.0, taxi_hdg)
    segs = []
    # (duration s, speed kt at start, speed kt at end, heading start, heading end,
    #  vs fpm, pitch start, pitch end, roll)
    segs.append((180, 12.0, 12.0, taxi_hdg, taxi_hdg, 0.0, 1.6, 1.6, -0.8))
    segs.append((20, 8.0, 8.0, taxi_hdg, 150.0, 0.0, 1.2, 1.2, 2.0))
    segs.append((30, 0.0, 65.0, 150.0, 150.0, 0.0, 0.4, 2.0, 0.0))
    segs.append((6, 65.0, 70.0, 150.0, 150.0, 300.0, 2.0, 10.0, 0.0))
    segs.append((60, 70.0, 80.0, 150.0, 150.0, 900.0, 10.0, 8.0, 0.0))
    segs.append((200, 80.0, 99.0, 150.0, 30.0, 700.0, 8.0, 6.0, -26.0))
    n = e = 0.0
    msl = G1000_FIELD_MSL_FT
    t0 = 6.0
    for dur, v0, v1, h0, h1, vs, p0, p1, roll in segs:
        dh = (h1 - h0 + 180.0) % 360.0 - 180.0
        if roll < 0 and dh > 0:
            dh -= 360.0
        steps = 50
        tau_end = min(dur, t - t0)
        for k in range(steps):
            a, b = tau_end * k / steps, tau_end * (k + 1) / steps
            m = 0.5 * (a + b) / dur
            v = (v0 + (v1 - v0) * m) * kt
            hd = math.radians(h0 + dh * m)
            n += v * (b - a) * math.cos(hd)
            e += v * (b - a) * math.sin(hd)
        msl += vs / 60.0 * tau_end
        if t - t0 <= dur:
            m = (t - t0) / dur
            hdg = (h0 + dh * m) % 360.0
            bank = roll if abs(dh) > 0 and 0.1 < m < 0.9 else roll * 0.2
            return (n, e, msl, v0 + (v1 - v0) * m, vs, p0 + (p1 - p0) * m, bank, hdg)
        t0 += dur
    raise ValueError(t)


def g1000():
    rows, gpx_pts = [], []
    for t in range(G1000_SECONDS):
        if t in G1000_MISSING:
            continue
        n, e, msl, gs, vs, pitch, roll, hdg_true = g1000_state(float(t))
        dlat, dlon = offset_deg(G1000_START_LAT, n, e)
        lat, lon = G1000_START_LAT + dlat, G1000_START_LON + dlon
        # A little deterministic texture so the values are not perfectly smooth.
        wob = math.sin(t * 0.7) * 0.15
        msl_r = round(msl + wob * 4.0, 1)
        altb = round(msl_r + G1000_BARO_FT, 1)
        hdg_mag = (hdg_true - G1000_MAGVAR_DEG) % 360.0
        loc = 16 * 3600 + 50 * 60 + 22 + t
        hh, mm, ss = loc // 3600, loc // 60 % 60, loc % 60
        attitude_ok = len(rows) >= 3  # AHRS still aligning in the first 3 rows
        if t == G1000_HDG_ROW_S:
            hdg_mag = 359.2
        ias = "" if t % 97 == 13 else f"{max(0.0, gs - 3.0):.2f}"  # empty cells here and there
        cells = {
            "Lcl Date": "2014-03-29", "Lcl Time": f"{hh:02d}:{mm:02d}:{ss:02d}", "UTCOfst": "-06:00",
            "AtvWpt": "", "Latitude": f"{lat:.7f}", "Longitude": f"{lon:.7f}", "AltB": f"{altb:.1f}",
            "BaroA": "29.96", "AltMSL": f"{msl_r:.1f}", "OAT": "18.5", "IAS": ias, "GndSpd": f"{gs:.2f}",
            "VSpd": f"{vs + wob * 10:.2f}",
            "Pitch": f"{pitch + wob:.2f}" if attitude_ok else "",
            "Roll": f"{roll + wob:.2f}" if attitude_ok else "",
            "LatAc": "0.01" if attitude_ok else "", "NormAc": "0.02" if attitude_ok else "",
            "HDG": f"{hdg_mag:.1f}" if attitude_ok else "", "TRK": f"{hdg_mag:.1f}",
            "volt1": "27.9", "E1 RPM": f"{1000 + 15 * gs:.1f}",
            "AltGPS": f"{msl_r + G1000_GEOID_FT:.1f}", "TAS": f"{gs:.0f}", "HSIS": "GPS",
            "WndSpd": "" if t < 30 else "4.10", "WndDr": "" if t < 30 else "190.0",
            "MagVar": f"{G1000_MAGVAR_DEG:.1f}", "GPSfix": "3D",
        }
        rows.append(", ".join(f"{cells[name]:>{w}}" for name, _, w in G1000_COLUMNS))
        utc_as_z = f"2014-03-29T{hh:02d}:{mm:02d}:{ss:02d}Z"  # GPSBabel ignores UTCOfst
        gpx_pts.append((lat, lon, altb * FT, utc_as_z))
    head = [
        '#airframe_info, log_version="1.00", airframe_name="SYNTHETIC Cessna T182T", '
        'unit_software_part_number="000-00000-00", unit_software_version="0.00", '
        'system_software_part_number="000-00000-00", system_id="synthetic", mode=NORMAL, ',
        "#SYNTHETIC: made up by tests/data/trajectories/synthetic/make_synthetic.py in the "
        "layout of a Garmin G1000 data log (no real flight)",
        "#" + ", ".join(f"{unit:>{w}}" for _, unit, w in G1000_COLUMNS)[1:],  # '#' on the units
        ", ".join(f"{name:>{w}}" for name, _, w in G1000_COLUMNS),
    ]
    write("g1000_synthetic.csv", "\n".join(head + rows))  # no final newline, as the G1000 writes it

    lats = [p[0] for p in gpx_pts]
    lons = [p[1] for p in gpx_pts]
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<!-- SYNTHETIC: made up by tests/data/trajectories/synthetic/make_synthetic.py from '
           'g1000_synthetic.csv, in the form GPSBabel writes a G1000 log as GPX (no real flight) -->',
           '<gpx version="1.0" creator="GPSBabel - https://www.gpsbabel.org" '
           'xmlns="http://www.topografix.com/GPX/1/0">',
           "  <time>1970-01-01T00:00:00Z</time>",
           f'  <bounds minlat="{min(lats):.9f}" minlon="{min(lons):.9f}" '
           f'maxlat="{max(lats):.9f}" maxlon="{max(lons):.9f}"/>',
           "  <trk>", "    <trkseg>"]
    for lat, lon, ele, tz in gpx_pts:
        out += [f'      <trkpt lat="{lat:.9f}" lon="{lon:.9f}">', f"        <ele>{ele:.3f}</ele>",
                f"        <time>{tz}</time>", "      </trkpt>"]
    out += ["    </trkseg>", "  </trk>", "</gpx>", ""]
    write("g1000_synthetic_gpx.gpx", "\n".join(out))
    return len(rows)


# ---------------------------------------------------------------- JSBSim C172 take-off

def jsbsim_c172():
    names = ["Time", "Elevator Position (deg)", "V_{Total} (ft/s)", "V_{North} (ft/s)",
             "V_{East} (ft/s)", "V_{Down} (ft/s)", "Altitude ASL (ft)", "Altitude AGL (ft)",
             "Phi (deg)", "Theta (deg)", "Psi (deg)", "Alpha (deg)", "Beta (deg)",
             "Latitude (deg)", "Longitude (deg)", "Weight (lbs)", "Mass (slug)"]
    lat_gc0, lon0 = 29.5939779, -95.1638040  # near Ellington Field, Texas (geocentric)
    field_ft = 2004.6  # JSBSim's ASL: radius above the ellipsoid radius at lat_gc
    rows = []
    n_m = e_m = 0.0
    for k in range(21):
        t = 10.0 * k
        v = min(110.0, 11.0 * t / 10.0)  # ft/s, accelerating down the runway then climbing
        climb = max(0.0, t - 60.0) * 0.9
        hdg = 200.0 + 0.3 * math.sin(t / 30.0)
        theta = 4.27 if k == 0 else (0.35 + (0.02 * k if t < 60 else 6.5 + math.sin(t / 17.0)))
        phi = 1.55 if k == 0 else 0.2 * math.sin(t / 23.0)
        if k > 0:
            n_m += v * FT * 10.0 * math.cos(math.radians(hdg))
            e_m += v * FT * 10.0 * math.sin(math.radians(hdg))
        dlat, dlon = offset_deg(lat_gc0, n_m, e_m)
        vals = [f"{t:g}", f"{-2.0 * math.sin(t / 40.0):.9f}", f"{v:.9f}",
                f"{v * math.cos(math.radians(hdg)):.9f}", f"{v * math.sin(math.radians(hdg)):.9f}",
                f"{-climb / 10.0:.9f}", f"{field_ft + climb:.5f}", f"{climb + 5.2:.5f}",
                f"{phi:.8f}", f"{theta:.8f}", f"{hdg:.6f}", f"{theta - 0.3:.8f}", "0",
                f"{lat_gc0 + dlat:.7f}", f"{lon0 + dlon:.7f}", f"{2300.0 - 0.01 * t:.5f}",
                f"{(2300.0 - 0.01 * t) / 32.174:.8f}"]
        rows.append(", ".join(f"{x:>11}" if i else x for i, x in enumerate(vals)))
    text = ("# SYNTHETIC: made up by tests/data/trajectories/synthetic/make_synthetic.py in the "
            "layout of JSBSim's CSV output (no real run)\n" + ", ".join(names) + "\n" + "\n".join(rows) + "\n")
    write("jsbsim_c172_synthetic.csv", text)


# ---------------------------------------------------------------- JSBSim orbit

def jsbsim_orbit():
    names = ["Time", "P (deg/s)", "Q (deg/s)", "R (deg/s)", "Altitude ASL (ft)", "Phi (deg)",
             "Theta (deg)", "Psi (deg)", "Latitude (deg)", "Latitude Geodetic (deg)", "Longitude (deg)"]
    mu = 3.986004418e14
    omega_earth = 7.2921159e-5
    r = A + 800000.0 * FT  # circular orbit: 800,000 ft above the equator's radius
    n = math.sqrt(mu / r ** 3)
    inc = math.radians(8.8)
    rows, lons = [], []
    for k in range(11):
        t = 1000.0 * k
        u = n * t
        x_i, y_i, z_i = r * math.cos(u), r * math.sin(u) * math.cos(inc), r * math.sin(u) * math.sin(inc)
        th = omega_earth * t
        x, y = x_i * math.cos(th) + y_i * math.sin(th), -x_i * math.sin(th) + y_i * math.cos(th)
        lat_gc = math.degrees(math.atan2(z_i, math.hypot(x, y)))
        lon = math.degrees(math.atan2(y, x))
        lat_gd, _ = geodetic_from_ecef(x, y, z_i)
        asl_ft = (r - jsbsim_sea_level_radius(lat_gc)) / FT
        # A tumbling body: attitude that jumps about between samples; Theta dips to -84.7°.
        phi = 1.27 if k == 0 else 75.0 * math.sin(2.3 * k + 0.4)
        theta = 1.41 if k == 0 else (-84.7 if k == 4 else 70.0 * math.sin(1.7 * k + 1.1))
        psi = 90.0 if k == 0 else (137.0 * k) % 360.0
        vals = [f"{t:g}", f"{15.0 + 0.001 * k:.12g}", f"{5.0 * math.cos(k):.12g}", f"{4.3 * math.sin(k):.12g}",
                f"{asl_ft:.3f}", f"{phi:.7f}", f"{theta:.7f}", f"{psi:.7f}", f"{lat_gc:.9g}", f"{lat_gd:.9g}",
                f"{lon:.9g}"]
        rows.append(",".join(vals))
        lons.append(lon)
    crossings = sum(1 for a, b in zip(lons, lons[1:]) if a > 90 and b < -90)
    assert crossings == 2, crossings
    text = ("# SYNTHETIC: made up by tests/data/trajectories/synthetic/make_synthetic.py in the "
            "layout of JSBSim's CSV output (no real run)\n" + ",".join(names) + "\n" + "\n".join(rows) + "\n")
    write("jsbsim_orbit_synthetic.csv", text)


if __name__ == "__main__":
    g1000()
    jsbsim_c172()
    jsbsim_orbit()
