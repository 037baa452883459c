#!/usr/bin/env python3
"""Prints the figures of a michi pod.json: steps with wall times, counts, peak RSS, iterations,
and the `validation` (orbits vs --reference-sp3, clocks vs --reference-clk, clock linear fits),
per system and the worst satellites and stations. Usage: scripts/pod-summary.py POD_JSON [--worst N]
Python 3 standard library only."""
import json
import statistics
import sys
from pathlib import Path


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    d = json.loads(Path(argv[1]).read_text())
    worst = int(argv[argv.index("--worst") + 1]) if "--worst" in argv else 5
    print(f"day {d.get('day')} {d.get('start')} .. {d.get('end')}")
    total = 0.0
    print("steps (wall time, counts):")
    for s in d.get("steps", []):
        total += s["seconds"]
        counts = ", ".join(f"{k} {v:g}" for k, v in s.get("counts", {}).items())
        print(f"  {s['name']:20s} {s['seconds']:9.1f} s   {counts}")
    print(f"  {'sum of steps':20s} {total:9.1f} s")
    print(f"peak RSS (pod.json): {d.get('peak_rss_mb', float('nan')):.0f} MB")
    print(f"observations {d.get('observations')}, parameters {d.get('parameters')} "
          f"(+ {d.get('epoch_parameters')} pre-eliminated epoch parameters), sigma0 {d.get('sigma0', 0):.3f}, "
          f"phase RMS {d.get('phase_rms_m', 0) * 100:.2f} cm, code RMS {d.get('code_rms_m', 0):.2f} m")
    for it in d.get("iterations", []):
        print(f"  iteration {it.get('number')}: sigma0 {it.get('sigma0', 0):.3f}, max orbit correction "
              f"{it.get('max_orbit_correction_m', 0):.3f} m, max station correction {it.get('max_station_correction_m', 0):.3f} m, "
              f"rejected {it.get('rejected')}, observations {it.get('observations')}")
    st = d.get("stations", [])
    used = [s for s in st if s.get("used")]
    print(f"stations: {len(used)} used of {len(st)}; left out: " +
          (", ".join(f"{s['station']} ({s.get('reason', '')})" for s in st if not s.get("used")) or "none"))
    sats = d.get("satellites", [])
    print(f"satellites: {sum(1 for s in sats if s.get('used'))} used of {len(sats)}; left out: " +
          (", ".join(f"{s['prn']} ({s.get('reason', '')})" for s in sats if not s.get("used")) or "none"))
    v = d.get("validation", {})
    o = v.get("orbits")
    if o:
        for sysname, p in o.get("per_system", {}).items():
            rac = p.get("rms_rac_m", [float("nan")] * 3)
            print(f"orbits vs reference, {sysname}: median 3D RMS {p['median_rms_3d_m'] * 100:.2f} cm over "
                  f"{p.get('satellites')} satellites (RMS R/A/C {rac[0] * 100:.2f}/{rac[1] * 100:.2f}/{rac[2] * 100:.2f} cm)")
        h = o.get("helmert")
        if h:
            print(f"  Helmert: T {[round(x * 1e3, 1) for x in h['translation_m']]} mm, R "
                  f"{[round(x, 3) for x in h['rotation_mas']]} mas, scale {h['scale_ppb']:.3f} ppb; "
                  f"RMS before/after {h.get('rms_before_m', 0) * 100:.2f}/{h.get('rms_after_m', 0) * 100:.2f} cm")
        qz = [s for s in o.get("satellites", []) if s["sat"].startswith("J")]
        for s in qz:
            r = s["rms_rac_m"]
            print(f"  {s['sat']}: 3D RMS {s['rms_3d_m'] * 100:.2f} cm (R/A/C {r[0] * 100:.2f}/{r[1] * 100:.2f}/{r[2] * 100:.2f}) {s.get('flag', '')}")
        ws = sorted(o.get("satellites", []), key=lambda s: -s["rms_3d_m"])[:worst]
        print("  worst: " + ", ".join(f"{s['sat']} {s['rms_3d_m'] * 100:.1f} cm" for s in ws))
    c = v.get("clocks")
    if c:
        gps = [s["rms_ns"] for s in c.get("satellites", []) if s["sat"].startswith("G") and not s.get("excluded")]
        qzs = [f"{s['sat']} {s['rms_ns']:.3f}" for s in c.get("satellites", []) if s["sat"].startswith("J")]
        print(f"clocks vs reference (one offset per epoch and per satellite removed): median RMS "
              f"{c.get('median_rms_ns', float('nan')):.3f} ns; GPS median "
              f"{statistics.median(gps) if gps else float('nan'):.3f} ns ({len(gps)} satellites); QZSS: {', '.join(qzs) or 'none'} ns")
        ws = sorted(c.get("satellites", []), key=lambda s: -s["rms_ns"])[:worst]
        print("  worst: " + ", ".join(f"{s['sat']} {s['rms_ns']:.3f} ns" for s in ws))
    cf = v.get("clock_fit", {}).get("per_system", {})
    for k, p in cf.items():
        print(f"clock linear fit of the product, {k}: median RMS {p['median_rms_ns']:.3f} ns ({p['satellites']} satellites)")
    wst = sorted(used, key=lambda s: -s.get("phase_rms_m", 0))[:worst]
    print("stations with the largest phase RMS: " + ", ".join(f"{s['station']} {s['phase_rms_m'] * 100:.2f} cm" for s in wst))
    if d.get("warnings"):
        print(f"warnings ({len(d['warnings'])}): " + "; ".join(d["warnings"][:5]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
