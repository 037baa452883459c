#!/usr/bin/python3
"""Orbit overlap RMS per satellite and component of campaigns side by side (the seed paper's
Fig. 14: radial / along-track / cross-track RMS of the 6 h overlaps for each QZSS satellite and
force model, with the paper's values for its a priori model).

    /usr/bin/python3 scripts/overlap-report.py [--png OUT.png [--plot-sats J01,J02,J03]] [--json OUT.json] LABEL=CAMPAIGN_OUT [...]

CAMPAIGN_OUT is the `out` folder of a campaign with 30 h arcs (scripts/campaign.sh; its
`overlaps/*.json` are read). Per satellite and component the RMS is pooled over every overlap
pair (sqrt of the sample-weighted mean of the squared pair RMS, the figure of Fig. 14 over a
year), beside the median of the pairs' 3D RMS (Fig. 13's daily figure); GPS as the median over
the GPS satellites of those pooled figures. The table is Markdown on standard output; the plot
needs matplotlib (Debian python3-matplotlib) and is skipped with a message without it.
"""

import argparse
import glob
import json
import math
import os
import statistics
import sys
import tempfile

# Seed paper, "Orbit overlap" and Fig. 14: radial RMS with the proposed a priori model, cm, and
# its improvement over ECOM2 without a priori (the ECOM2 value follows as apriori / (1 - gain)).
PAPER_RADIAL_APRIORI_CM = {"J01": 10.8, "J02": 8.0, "J03": 5.7}
PAPER_GAIN = {"J01": 0.265, "J02": 0.226, "J03": 0.568}
COMPONENTS = (("rms_radial_m", "R"), ("rms_along_m", "A"), ("rms_cross_m", "C"))


def read_campaign(folder):
    """{sat: {"n": samples, "sq": {comp: sum n*rms^2}, "pairs3d": [rms_3d_m, ...]}}, pairs read."""
    files = sorted(glob.glob(os.path.join(folder, "overlaps", "*.json")))
    if not files:
        sys.exit(f"overlap-report: no overlaps/*.json under {folder} (a campaign with arc: 30h?)")
    sats = {}
    for path in files:
        try:
            with open(path) as f:
                rep = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit(f"overlap-report: {path}: not an overlap JSON ({e})")
        for s in rep.get("satellites", []):
            n = s.get("samples") or 0
            if n <= 0 or s.get("rms_3d_m") is None:
                continue
            e = sats.setdefault(s["sat"], {"n": 0, "sq": {c: 0.0 for c, _ in COMPONENTS}, "pairs3d": []})
            e["n"] += n
            for c, _ in COMPONENTS:
                e["sq"][c] += n * s[c] ** 2
            e["pairs3d"].append(s["rms_3d_m"])
    return sats, len(files)


def pooled(e):
    """Pooled R/A/C/3D RMS in cm and the median pair 3D RMS in cm."""
    rac = [100 * math.sqrt(e["sq"][c] / e["n"]) for c, _ in COMPONENTS]
    return {"R": rac[0], "A": rac[1], "C": rac[2], "3D": math.sqrt(sum(v * v for v in rac)),
            "median_pair_3d": 100 * statistics.median(e["pairs3d"]), "pairs": len(e["pairs3d"])}


def summarize(campaigns):
    out = {}
    for label, folder in campaigns:
        sats, npairs = read_campaign(folder)
        per = {s: pooled(e) for s, e in sorted(sats.items())}
        gps = [v for s, v in per.items() if s.startswith("G")]
        g = {k: statistics.median(v[k] for v in gps) for k in ("R", "A", "C", "3D", "median_pair_3d")} if gps else {}
        out[label] = {"folder": folder, "pairs": npairs, "satellites": per, "gps_median": g}
    return out


def gps_cell(g):
    if not g:
        return ""
    return f"{g['R']:.1f} / {g['A']:.1f} / {g['C']:.1f} (3D {g['3D']:.1f}; median pair 3D {g['median_pair_3d']:.1f})"


def markdown(summary):
    labels = list(summary)
    qzss = sorted({s for v in summary.values() for s in v["satellites"] if s.startswith("J")})
    lines = ["QZSS 6 h overlap RMS per satellite, pooled over the pairs (cm; R / A / C, 3D; "
             "the paper's Fig. 14 radial for its a priori model and the ECOM2 value its gain implies)", "",
             "| satellite | " + " | ".join(f"{l} R / A / C" for l in labels) + " | paper R a priori / ECOM2 |",
             "|---" * (len(labels) + 2) + "|"]
    for s in qzss:
        cells = []
        for l in labels:
            v = summary[l]["satellites"].get(s)
            cells.append(f"{v['R']:.1f} / {v['A']:.1f} / {v['C']:.1f}" if v else "")
        paper = ""
        if s in PAPER_RADIAL_APRIORI_CM:
            a = PAPER_RADIAL_APRIORI_CM[s]
            paper = f"{a:.1f} / {a / (1 - PAPER_GAIN[s]):.1f}"
        lines.append(f"| {s} | " + " | ".join(cells) + f" | {paper} |")
    lines.append("| GPS median | " + " | ".join(gps_cell(summary[l]["gps_median"]) for l in labels) + " | |")
    lines.append("")
    lines.append("pairs: " + ", ".join(f"{l} {summary[l]['pairs']}" for l in labels))
    return "\n".join(lines)


def plot(summary, path, sats):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("overlap-report: no matplotlib (run with /usr/bin/python3): plot skipped", file=sys.stderr)
        return
    labels = list(summary)
    qzss = [s for s in sats if any(s in v["satellites"] for v in summary.values())]
    if not qzss:
        print("overlap-report: none of " + ",".join(sats) + " in the overlaps: plot skipped", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), sharey=True)
    width = 0.8 / (len(labels) + 1)
    for ax, (_, comp) in zip(axes, COMPONENTS):
        for i, l in enumerate(labels):
            vals = [summary[l]["satellites"].get(s, {}).get(comp, float("nan")) for s in qzss]
            ax.bar([k + i * width for k in range(len(qzss))], vals, width, label=l)
        if comp == "R":
            ax.bar([k + len(labels) * width for k in range(len(qzss))],
                   [PAPER_RADIAL_APRIORI_CM.get(s, float("nan")) for s in qzss], width,
                   label="paper a priori", color="0.6", hatch="//")
        ax.set_xticks([k + 0.4 - width / 2 for k in range(len(qzss))])
        ax.set_xticklabels(qzss)
        ax.set_title({"R": "radial", "A": "along-track", "C": "cross-track"}[comp])
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("6 h overlap RMS (cm)")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".", suffix=".png")
    os.close(fd)
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def write_json(summary, path):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".")
    with os.fdopen(fd, "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(tmp, path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("campaigns", nargs="+", metavar="LABEL=CAMPAIGN_OUT")
    p.add_argument("--png", default="")
    p.add_argument("--json", default="")
    p.add_argument("--plot-sats", default="J01,J02,J03",
                   help="satellites of the plot (default the IGSO ones of Fig. 14; the GEO J07's metres would hide them)")
    a = p.parse_args()
    campaigns = []
    for c in a.campaigns:
        label, sep, folder = c.partition("=")
        if not sep:
            label, folder = os.path.basename(os.path.normpath(c)), c
        campaigns.append((label, folder))
    summary = summarize(campaigns)
    print(markdown(summary))
    if a.json:
        write_json(summary, a.json)
    if a.png:
        plot(summary, a.png, [x for x in a.plot_sats.split(",") if x])


if __name__ == "__main__":
    main()
