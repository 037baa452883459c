#!/usr/bin/env python3
"""michi pod on a `michi simulate` network: station coordinates and ZTD against the truth.

Usage: scripts/pod-vs-truth.py POD_JSON SIM_DIR [--worst N]

Coordinates: pod.json stations `position_ecef_m` minus SIM_DIR/truth/stations.json
`position_ecef_m` (the SINEX positions the observations were simulated with), in the local
E/N/U of the truth; the median horizontal and the median |up| over the used stations (all, and
those not `fiducial`), with pod.json `difference_to_apriori_m` beside (the same figure when the
a priori is that SINEX). ZTD: pod.json stations `ztd_m` `value` at its nodes (every 2 h) minus the
truth ZTD of SIM_DIR/truth/troposphere/NAME.txt at the same epoch (within 1 s); RMS per station,
median over stations. Python 3 standard library only.
"""
import json
import math
import statistics
import sys
from datetime import datetime
from pathlib import Path


def enu(ref, d):
    x, y, z = ref
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    # geodetic latitude (GRS80/WGS84, a few iterations)
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    lat = math.atan2(z, p * (1 - e2))
    for _ in range(5):
        n = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
        h = p / math.cos(lat) - n
        lat = math.atan2(z, p * (1 - e2 * n / (n + h)))
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    e = -so * d[0] + co * d[1]
    nn = -sl * co * d[0] - sl * so * d[1] + cl * d[2]
    u = cl * co * d[0] + cl * so * d[1] + sl * d[2]
    return e, nn, u


def parse_epoch(s):
    s = s.rstrip("Z")
    if "." in s:
        s = s[: s.index(".") + 7]
        return datetime.strptime(s, "%Y-%m-%dT%H:%M:%S.%f")
    return datetime.strptime(s, "%Y-%m-%dT%H:%M:%S")


def read_truth_ztd(path):
    out = {}
    for line in path.read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        f = line.split()
        out[parse_epoch(f[0])] = float(f[3])
    return out


def median(v):
    return statistics.median(v) if v else float("nan")


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    pod = json.loads(Path(argv[1]).read_text())
    sim = Path(argv[2])
    worst = int(argv[argv.index("--worst") + 1]) if "--worst" in argv else 5
    truth = {s["code"]: s for s in json.loads((sim / "truth/stations.json").read_text())["stations"]}
    rows = []
    for st in pod["stations"]:
        if not st.get("used", False):
            continue
        code = st["station"][:4]
        t = truth.get(code)
        if t is None:
            continue
        d = [a - b for a, b in zip(st["position_ecef_m"], t["position_ecef_m"])]
        e, n, u = enu(t["position_ecef_m"], d)
        da = st.get("difference_to_apriori_m", {})
        ztd_file = sim / "truth/troposphere" / (t["name"] + ".txt")
        ztd_rms, ztd_n = float("nan"), 0
        if ztd_file.exists() and st.get("ztd_m"):
            tz = read_truth_ztd(ztd_file)
            diffs = []
            for node in st["ztd_m"]:
                ep = parse_epoch(node["epoch"])
                if ep in tz:
                    diffs.append(node["value"] - tz[ep])
            if diffs:
                ztd_rms = math.sqrt(sum(x * x for x in diffs) / len(diffs))
                ztd_n = len(diffs)
        rows.append(dict(code=code, fid=st.get("fiducial", False), src=st.get("apriori_source", ""),
                         e=e, n=n, u=u, h=math.hypot(e, n),
                         da_h=math.hypot(da.get("east", float("nan")), da.get("north", float("nan"))),
                         da_u=da.get("up", float("nan")), ztd=ztd_rms, ztd_n=ztd_n))
    if not rows:
        print("no used station of pod.json is in the truth")
        return 1
    sources = sorted({r["src"] for r in rows})
    print(f"stations used and in the truth: {len(rows)} (a priori sources: {', '.join(sources)}; "
          f"fiducial: {sum(r['fid'] for r in rows)})")
    for label, sel in (("all used", rows), ("non-fiducial", [r for r in rows if not r["fid"]])):
        if not sel:
            print(f"coordinates vs truth, {label}: none")
            continue
        print(f"coordinates vs truth, {label} ({len(sel)}): median horizontal "
              f"{median([r['h'] for r in sel]) * 1e3:.1f} mm, median |up| "
              f"{median([abs(r['u']) for r in sel]) * 1e3:.1f} mm; mean E/N/U "
              f"{statistics.mean(r['e'] for r in sel) * 1e3:.1f}/{statistics.mean(r['n'] for r in sel) * 1e3:.1f}/"
              f"{statistics.mean(r['u'] for r in sel) * 1e3:.1f} mm; (pod.json difference_to_apriori: median "
              f"horizontal {median([r['da_h'] for r in sel]) * 1e3:.1f} mm, |up| "
              f"{median([abs(r['da_u']) for r in sel]) * 1e3:.1f} mm)")
    ztd = [r for r in rows if r["ztd_n"] > 0]
    print(f"ZTD vs truth at the pod nodes ({len(ztd)} stations, {sum(r['ztd_n'] for r in ztd)} nodes): median RMS "
          f"{median([r['ztd'] for r in ztd]) * 1e3:.1f} mm, max {max((r['ztd'] for r in ztd), default=float('nan')) * 1e3:.1f} mm")
    print(f"worst {worst} stations by 3D error (E/N/U mm, ZTD RMS mm):")
    for r in sorted(rows, key=lambda r: -(r["h"] ** 2 + r["u"] ** 2))[:worst]:
        print(f"  {r['code']} {'fiducial' if r['fid'] else 'free':8s} {r['e'] * 1e3:8.1f} {r['n'] * 1e3:8.1f} "
              f"{r['u'] * 1e3:8.1f}   ZTD {r['ztd'] * 1e3:6.1f}")
    print(f"worst {worst} stations by ZTD RMS (mm):",
          ", ".join(f"{r['code']} {r['ztd'] * 1e3:.1f}" for r in sorted(ztd, key=lambda r: -r["ztd"])[:worst]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
