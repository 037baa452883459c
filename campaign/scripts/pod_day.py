#!/usr/bin/env python3
"""The daily job of a `job: pod` campaign (campaign rule `day`): michi pod, then the campaign's files.

    pod_day.py --michi BIN --michi-opts "..." --pod-dir DIR --json FIT.json --sp3 DAY.sp3 \
               --arc-sp3 ARC.sp3 -- POD-ARGS...

Runs `BIN OPTS pod POD-ARGS --out DIR` and then writes, each atomically (temporary name, then
rename), what the campaign's other rules read:
  - DAY.sp3: the day's 24 h product (products/*_ORB.SP3);
  - ARC.sp3: the whole arc (products/arc/*.SP3 for 30 h arcs, else the day's product): the next
    day's a priori and the overlaps' input;
  - FIT.json: summary.py's day entry, `satellites` with `sat` and, where the run had a reference
    (--reference-sp3), `rms_3d_m` of the product against it; else `skipped` says why; plus
    `pod` (the run's counts, RMS, warnings and overlap) taken from DIR/pod.json.
"""
import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys


def copy_atomically(src, dst):
    shutil.copyfile(src, dst + ".tmp")
    os.replace(dst + ".tmp", dst)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--michi", required=True)
    p.add_argument("--michi-opts", default="")
    p.add_argument("--pod-dir", required=True)
    p.add_argument("--json", required=True)
    p.add_argument("--sp3", required=True)
    p.add_argument("--arc-sp3", required=True)
    p.add_argument("pod_args", nargs=argparse.REMAINDER)
    a = p.parse_args()
    args = [x for x in a.pod_args if x != "--"]
    cmd = [a.michi, *shlex.split(a.michi_opts), "pod", *args, "--out", a.pod_dir]
    print("# " + " ".join(shlex.quote(c) for c in cmd), flush=True)
    r = subprocess.run(cmd)
    if r.returncode != 0:
        sys.exit(f"pod_day: michi pod failed (exit {r.returncode})")
    with open(os.path.join(a.pod_dir, "pod.json")) as f:
        j = json.load(f)
    day = j["products"]["orbits"]
    arc = j["products"].get("arc_orbits", day)
    rms = {s["sat"]: s["rms_3d_m"] for s in j.get("validation", {}).get("orbits", {}).get("satellites", [])}
    sats = []
    for s in j["satellites"]:
        e = {"sat": s["prn"]}
        if not s["used"]:
            e["skipped"] = s.get("reason", "not used")
        elif s["prn"] in rms:
            e["rms_3d_m"] = rms[s["prn"]]
        else:
            e["skipped"] = "no reference orbit (pod_reference) to compare with"
        sats.append(e)
    fit = {"job": "pod", "day": j["day"], "arc_h": j.get("arc_h"), "satellites": sats,
           "pod": {k: j.get(k) for k in ("observations", "parameters", "sigma0", "phase_rms_m", "code_rms_m",
                                         "warnings", "overlap", "products")}}
    copy_atomically(day, a.sp3)
    copy_atomically(arc, a.arc_sp3)
    with open(a.json + ".tmp", "w") as f:
        json.dump(fit, f, indent=1)
    os.replace(a.json + ".tmp", a.json)


if __name__ == "__main__":
    main()
