#!/usr/bin/python3
"""Generates the sun's reference vectors and ephemeris table from ERFA (IAU 2006/2000A).

Run from the repository root with Debian's python3-erfa and python3-numpy:

    /usr/bin/python3 tests/data/sun/make_sun_data.py

It writes, deterministically (fixed seed):
  tests/data/sun/sun_vectors.csv   topocentric sun directions, the accuracy reference
  tests/data/sun/time_vectors.csv  TAI-UTC and UTC -> TT / UT1 Julian dates
  sim/src/sun_table.cpp            Chebyshev table of the geocentric apparent sun (CIRS)

The reference direction is the full ERFA chain, per observer: Earth from eraEpv00, light
time, the observer's GCRS position and velocity (eraPvtob, eraC2i06a), aberration with the
observer's barycentric velocity (eraAb), then GCRS -> ITRS by eraC2t06a with UT1 = UTC
(dut1 = 0) and no polar motion, and the WGS84 ENU axes at the observer. No refraction.

The table is a different product: the geocentric apparent sun in CIRS (light time and
annual aberration included, i.e. the part that does not depend on the observer), fitted
by Chebyshev series in TT over 32-day segments. sim/src/sun.cpp adds Earth rotation,
parallax and diurnal aberration itself. Sample times of the vectors are random and not
the fit nodes, so the tests measure the table's interpolation error, not its nodes.
"""
import os
import sys

import erfa
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
AU = 149597870700.0  # m (ERFA_DAU)
C_AU_PER_DAY = 173.1446326846693  # ERFA_DC
OMEGA_EARTH = 2.0 * np.pi * 1.00273781191135448 / 86400.0  # rad/s, ERA rate

TABLE_START_JD_TT = 2433191.5  # 1949-12-01 TT
SEGMENT_DAYS = 32
DEGREE = 12
SEGMENTS = 1728  # 1949-12-01 .. 2101-02-06 TT: the whole of 1950..2100 UTC with a margin
SCALE = 1e9  # coefficients stored as integers of 1e-9 au

DEG = np.pi / 180.0


def geocentric_apparent_cirs(tt1, tt2):
    """Geocentric apparent sun, CIRS, au: light time and annual aberration applied."""
    pvh, pvb = erfa.epv00(tt1, tt2)
    ph, vh, vb = pvh["p"], pvh["v"], pvb["v"]
    p = -ph
    tau = np.linalg.norm(p, axis=-1) / C_AU_PER_DAY
    p = p - (vb - vh) * tau[:, None]  # the sun's barycentric motion during the light time
    dist = np.linalg.norm(p, axis=-1)
    v = vb / C_AU_PER_DAY
    bm1 = np.sqrt(1.0 - np.sum(v * v, axis=-1))
    u = erfa.ab(p / dist[:, None], v, dist, bm1)
    return np.einsum("nij,nj->ni", erfa.c2i06a(tt1, tt2), u) * dist[:, None]


def utc_fields(iso):
    date, t = iso.rstrip("Z").split("T")
    y, mo, d = (int(x) for x in date.split("-"))
    h, mi, s = t.split(":")
    return y, mo, d, int(h), int(mi), float(s)


def topocentric_reference(isos, lat, lon, h):
    """Full ERFA topocentric geometric direction of the sun: ENU and ECEF unit vectors."""
    f = [utc_fields(s) for s in isos]
    u1, u2 = erfa.dtf2d("UTC", [x[0] for x in f], [x[1] for x in f], [x[2] for x in f],
                        [x[3] for x in f], [x[4] for x in f], [x[5] for x in f])
    tai1, tai2 = erfa.utctai(u1, u2)
    tt1, tt2 = erfa.taitt(tai1, tai2)
    ut11, ut12 = erfa.utcut1(u1, u2, 0.0)
    pvh, pvb = erfa.epv00(tt1, tt2)
    ph, vh, vb = pvh["p"], pvh["v"], pvb["v"]
    rc2i = erfa.c2i06a(tt1, tt2)
    era = erfa.era00(ut11, ut12)
    sp = erfa.sp00(tt1, tt2)
    pv = erfa.pvtob(lon * DEG, lat * DEG, h, 0.0, 0.0, sp, era)  # CIRS-aligned, m and m/s
    obs_p = np.einsum("nji,nj->ni", rc2i, pv["p"]) / AU  # GCRS, au
    obs_v = np.einsum("nji,nj->ni", rc2i, pv["v"]) * 86400.0 / AU  # au/day
    p = -ph - obs_p
    tau = np.linalg.norm(p, axis=-1) / C_AU_PER_DAY
    p = p - (vb - vh) * tau[:, None]
    dist = np.linalg.norm(p, axis=-1)
    v = (vb + obs_v) / C_AU_PER_DAY
    bm1 = np.sqrt(1.0 - np.sum(v * v, axis=-1))
    u = erfa.ab(p / dist[:, None], v, dist, bm1)
    rc2t = erfa.c2t06a(tt1, tt2, ut11, ut12, 0.0, 0.0)
    ecef = np.einsum("nij,nj->ni", rc2t, u)
    sl, cl = np.sin(lon * DEG), np.cos(lon * DEG)
    sf, cf = np.sin(lat * DEG), np.cos(lat * DEG)
    east = np.stack([-sl, cl, np.zeros_like(sl)], -1)
    north = np.stack([-sf * cl, -sf * sl, cf], -1)
    up = np.stack([cf * cl, cf * sl, sf], -1)
    enu = np.stack([np.sum(ecef * east, -1), np.sum(ecef * north, -1), np.sum(ecef * up, -1)], -1)
    return enu, ecef


def iso_from_jd_utc(u1, u2):
    y, mo, d, hmsf = erfa.d2dtf("UTC", 9, u1, u2)
    return ["%04d-%02d-%02dT%02d:%02d:%02d.%09dZ" % (y[i], mo[i], d[i], *hmsf[i]) for i in range(len(y))]


def write_table():
    n = SEGMENTS
    nodes = np.cos(np.pi * (np.arange(2 * (DEGREE + 1)) + 0.5) / (2 * (DEGREE + 1)))
    starts = TABLE_START_JD_TT + SEGMENT_DAYS * np.arange(n)
    jd = (starts[:, None] + (nodes[None, :] + 1.0) * SEGMENT_DAYS / 2.0).ravel()
    p = geocentric_apparent_cirs(np.full_like(jd, 2400000.5), jd - 2400000.5).reshape(n, len(nodes), 3)
    coefs = np.empty((n, 3, DEGREE + 1), dtype=np.int64)
    for s in range(n):
        for axis in range(3):
            c = np.polynomial.chebyshev.chebfit(nodes, p[s, :, axis], DEGREE)
            coefs[s, axis] = np.round(c * SCALE).astype(np.int64)
    assert np.all(np.abs(coefs) < 2**31)
    end = TABLE_START_JD_TT + SEGMENT_DAYS * n
    y, mo, d, _ = erfa.d2dtf("TT", 0, end, 0.0)
    out = os.path.join(ROOT, "sim", "src", "sun_table.cpp")
    with open(out, "w") as fh:
        fh.write("// Generated by tests/data/sun/make_sun_data.py from ERFA (IAU 2006/2000A): do not edit.\n")
        fh.write("// Geocentric apparent sun in CIRS (au, light time and annual aberration included),\n")
        fh.write("// Chebyshev series in TT over %d-day segments from JD %.1f TT (1949-12-01) to JD\n" % (SEGMENT_DAYS, TABLE_START_JD_TT))
        fh.write("// %.1f TT (%04d-%02d-%02d), degree %d, coefficients in units of 1e-9 au.\n" % (end, y, mo, d, DEGREE))
        fh.write("// Layout: [segment][axis x, y, z][coefficient 0..%d].\n" % DEGREE)
        fh.write('#include "sun_table.h"\n\nnamespace skylit::sim::detail {\n\n')
        fh.write("const std::int32_t kSunCirsChebyshev[kSunTableSegments * 3 * (kSunTableDegree + 1)] = {\n")
        for s in range(n):
            fh.write(",".join(str(int(v)) for v in coefs[s].ravel()) + ",\n")
        fh.write("};\n\n}  // namespace skylit::sim::detail\n")
    print("wrote", out, "segments", n, "ending", y, mo, d)


def write_sun_vectors(rng):
    rows = []
    # Random instants over 1950-01-01 .. 2101-01-01 UTC and random observers.
    n = 3000
    j0 = 2433282.5
    j1 = 2488434.5
    u = rng.uniform(0, j1 - j0, n)
    isos = iso_from_jd_utc(np.full(n, j0), u)
    lat = np.degrees(np.arcsin(rng.uniform(-1, 1, n)))
    lon = rng.uniform(-180, 180, n)
    h = rng.uniform(-500, 100000, n)
    for i in range(n):
        rows.append(("random", isos[i], lat[i], lon[i], h[i]))
    # Hard cases.
    hard = [
        ("spa_example", "2003-10-17T19:30:30Z", 39.742476, -105.1786, 1830.14),
        ("north_pole", "2020-06-21T12:00:00Z", 90.0, 0.0, 0.0),
        ("north_pole_lon", "2020-06-21T12:00:00Z", 90.0, 123.0, 0.0),
        ("south_pole", "2020-12-21T00:00:00Z", -90.0, 0.0, 2835.0),
        ("south_pole_lon", "2020-12-21T00:00:00Z", -90.0, -45.0, 2835.0),
        ("north_pole_night", "2020-12-21T12:00:00Z", 90.0, 0.0, 0.0),
        ("antimeridian_p180", "2015-03-20T12:00:00Z", -17.5, 180.0, 10.0),
        ("antimeridian_m180", "2015-03-20T12:00:00Z", -17.5, -180.0, 10.0),
        ("antimeridian_p179", "2015-03-20T12:00:00Z", -17.5, 179.9999, 10.0),
        ("antimeridian_m179", "2015-03-20T12:00:00Z", -17.5, -179.9999, 10.0),
        ("leap_2016_before", "2016-12-31T23:59:59.500Z", 48.0, 11.0, 500.0),
        ("leap_2016_during", "2016-12-31T23:59:60.500Z", 48.0, 11.0, 500.0),
        ("leap_2016_after", "2017-01-01T00:00:00.500Z", 48.0, 11.0, 500.0),
        ("leap_1998_during", "1998-12-31T23:59:60.250Z", -33.9, 151.2, 0.0),
        ("leap_1972_during", "1972-06-30T23:59:60.000Z", 0.0, 0.0, 0.0),
        ("y2100_0228", "2100-02-28T12:00:00Z", 30.0, 30.0, 0.0),
        ("y2100_0301", "2100-03-01T12:00:00Z", 30.0, 30.0, 0.0),
        ("y2100_end", "2100-12-31T23:59:59Z", 52.0, 0.0, 0.0),
        ("y1950_start", "1950-01-01T00:00:00Z", 52.0, 0.0, 0.0),
        ("high_100km", "2024-04-08T18:00:00Z", 30.0, -100.0, 100000.0),
        ("low_m500", "2024-04-08T18:00:00Z", 31.5, 35.5, -500.0),
    ]
    # 2100-02-28 00:00 .. 2100-03-02 00:00 UTC every 3 hours (2100 is not a leap year).
    d1, d2 = erfa.cal2jd(2100, 2, 28)
    for k, iso in enumerate(iso_from_jd_utc(np.full(17, d1), d2 + np.arange(17) / 8.0)):
        hard.append(("y2100_feb_%02d" % k, iso, 10.0, 20.0, 0.0))
    # The sun near the zenith and near the horizon: observers at the subsolar point (geocentric
    # latitude, so the elevation is within 0.01 degree of 90) and 90 +- a little degrees away.
    times = ["1987-03-11T07:13:00Z", "2003-06-21T12:00:00Z", "2044-11-02T16:40:00Z", "2099-09-23T03:00:00Z"]
    _, sub = topocentric_reference(times, np.zeros(4), np.zeros(4), np.zeros(4))
    for k, iso in enumerate(times):
        la = np.degrees(np.arcsin(sub[k, 2]))
        lo = np.degrees(np.arctan2(sub[k, 1], sub[k, 0]))
        hard.append(("near_zenith_%d" % k, iso, la, lo, 0.0))
        for off in (-1.0, -0.5, 0.0, 0.5, 1.0):
            la2, lo2 = (la - 90.0 - off, lo) if la >= 0 else (la + 90.0 + off, lo)
            if la2 > 90.0:  # over the pole: continue down the opposite meridian
                la2, lo2 = 180.0 - la2, (lo + 360.0) % 360.0 - 180.0
            hard.append(("near_horizon_%d_%+.1f" % (k, off), iso, la2, lo2, 0.0))
    for name, iso, la, lo, hm in hard:
        rows.append((name, iso, la, lo, hm))
    isos = [r[1] for r in rows]
    la = np.array([r[2] for r in rows])
    lo = np.array([r[3] for r in rows])
    hm = np.array([r[4] for r in rows])
    enu, ecef = topocentric_reference(isos, la, lo, hm)
    az = np.degrees(np.arctan2(enu[:, 0], enu[:, 1])) % 360.0
    el = np.degrees(np.arcsin(np.clip(enu[:, 2], -1, 1)))
    out = os.path.join(ROOT, "tests", "data", "sun", "sun_vectors.csv")
    with open(out, "w") as fh:
        fh.write("# ERFA (pyerfa %s) topocentric geometric sun, IAU 2006/2000A, UT1=UTC, no polar motion.\n" % erfa.__version__)
        fh.write("# Made by tests/data/sun/make_sun_data.py; do not edit.\n")
        fh.write("case,utc_iso,lat_deg,lon_deg,height_m,enu_x,enu_y,enu_z,ecef_x,ecef_y,ecef_z,az_deg,el_deg\n")
        for i, r in enumerate(rows):
            vals = [la[i], lo[i], hm[i], *enu[i], *ecef[i], az[i], el[i]]
            fh.write("%s,%s," % (r[0], r[1]) + ",".join("%.17g" % v for v in vals) + "\n")
    print("wrote", out, len(rows), "rows")


def write_time_vectors(rng):
    out = os.path.join(ROOT, "tests", "data", "sun", "time_vectors.csv")
    with open(out, "w") as fh:
        fh.write("# ERFA (pyerfa %s) eraDat and UTC -> TT, UT1 (dut1 = 0). Made by make_sun_data.py.\n" % erfa.__version__)
        fh.write("kind,year,month,day,fraction,tai_minus_utc_s\n")
        for y in range(1950, 2101):
            for mo in range(1, 13):
                for d, fd in ((1, 0.0), (15, 0.5), (28, 0.999)):
                    fh.write("dat,%d,%d,%d,%.17g,%.17g\n" % (y, mo, d, fd, erfa.dat(y, mo, d, fd)))
        fh.write("kind,utc_iso,jd_tt_1,jd_tt_2,jd_ut1_1,jd_ut1_2,jd_utc_1,jd_utc_2\n")
        n = 400
        u = rng.uniform(0, 2488434.5 - 2433282.5, n)
        isos = iso_from_jd_utc(np.full(n, 2433282.5), u)
        isos += ["2016-12-31T23:59:60.500000000Z", "2016-12-31T23:59:59.999999999Z",
                 "2017-01-01T00:00:00.000000000Z", "1972-06-30T23:59:60.999999999Z",
                 "1965-03-01T12:00:00.000000000Z", "1961-07-31T23:59:59.000000000Z",
                 "2100-02-28T23:59:59.000000000Z", "2100-03-01T00:00:00.000000000Z"]
        for iso in isos:
            f = utc_fields(iso)
            u1, u2 = erfa.dtf2d("UTC", *f)
            t1, t2 = erfa.taitt(*erfa.utctai(u1, u2))
            ut1a, ut1b = erfa.utcut1(u1, u2, 0.0)
            fh.write("jd,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n" % (iso, t1, t2, ut1a, ut1b, u1, u2))
    print("wrote", out)


def main():
    import warnings
    warnings.simplefilter("ignore")  # ERFA's "dubious year" warnings past 2100 and before 1960
    rng = np.random.default_rng(20240408)
    if "--vectors-only" not in sys.argv:
        write_table()
    write_sun_vectors(rng)
    write_time_vectors(rng)


if __name__ == "__main__":
    main()
