#!/usr/bin/env python3
"""Two `michi ppp --json` results of one station side by side: IF phase RMS (all and per
system), code RMS, kept fraction, and the position difference A - B in E/N/U at B's position.
Used by scripts/acceptance-pod-products.sh and scripts/acceptance-pod-ccj2.sh.
Usage: ppp-difference.py A.json NAME_A B.json NAME_B"""
import json
import math
import sys


def enu(ref, d):
    lat, lon = math.radians(ref["lat_deg"]), math.radians(ref["lon_deg"])
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return (-so * d[0] + co * d[1], -sl * co * d[0] - sl * so * d[1] + cl * d[2],
            cl * co * d[0] + cl * so * d[1] + sl * d[2])


def main(argv):
    if len(argv) != 5:
        sys.exit(__doc__)
    (a, name_a), (b, name_b) = ((json.load(open(argv[i])), argv[i + 1]) for i in (1, 3))
    for name, r in ((name_a, a), (name_b, b)):
        per = r.get("per_system", {})
        systems = ", ".join(f"{k} {v['phase_rms_m'] * 100:.2f} cm ({v['observations']} obs)" for k, v in sorted(per.items()))
        print(f"   {name:14s}: IF phase RMS {r['phase_rms_m'] * 100:.2f} cm (per system: {systems}), code RMS "
              f"{r['code_rms_m']:.2f} m, kept {r['kept_fraction'] * 100:.1f} %, {r['kept_phase']} phase obs, "
              f"skipped satellites {r.get('skipped_satellites', [])}")
    d = [x - y for x, y in zip(a["position_ecef_m"], b["position_ecef_m"])]
    e, n, u = enu(b["position_geodetic"], d)
    print(f"   position ({name_a} - {name_b}): E {e * 1e3:.1f} N {n * 1e3:.1f} U {u * 1e3:.1f} mm, "
          f"3D {math.sqrt(e * e + n * n + u * u) * 1e3:.1f} mm")


if __name__ == "__main__":
    main(sys.argv)
