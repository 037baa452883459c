#!/usr/bin/env bash
# Campaign.PodTwoDays: a `job: pod` campaign (michi pod as the daily job) of 2019-098..099 on a
# tiny simulated network: michi simulate of 8 stations over 2019-097 00:00 .. 2019-100 00:00
# (WUM MGEX finals as truth, GPS, one file per station spanning the 72 h), 30 h arcs at 15 min.
# Checks: both days done, the second with the first's arc as a priori; the day products against
# the WUM orbits; the 6 h overlap; G32 (absent from WUM on 099, so seen 3 h of the 099 arc) left
# out by pod.min_satellite_hours. Then day 099 is deleted and the campaign rerun: exactly day 099,
# the overlap and the summary are redone.
# Usage: campaign_pod_test.sh MICHI_BINARY        Exit 77 = skipped (CTest SKIP_RETURN_CODE).
set -euo pipefail
michi="$1"
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
data="${MICHI_DATA:-$repo/../shared/data}"
skip() { echo "Campaign.PodTwoDays: skipped: $*"; exit 77; }
command -v snakemake >/dev/null || skip "snakemake not found (scripts/setup.sh installs it)"
wum="$data/sp3/wum_2019_097-106"
truth=()
for doy in 097 098 099; do
  f="$wum/WUM0MGXFIN_2019${doy}0000_01D_15M_ORB.SP3"
  [ -f "$f" ] || skip "$f absent (real data in ../shared/data)"
  truth+=("$f")
done
sinex="$data/sinex/JAX0MGXFIN_20202440000_01D_000_SOL.SNX"
[ -f "$sinex" ] || skip "$sinex absent"
[ -x "$michi" ] || { echo "FAIL: no michi binary $michi"; exit 1; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/michi-campaign-pod-test.XXXXXX")"
[ -n "${MICHI_KEEP_TMP:-}" ] || trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$michi" --data "$data" simulate --truth-sp3 "${truth[@]}" --stations "$sinex" --sites ALIC,BRUX,CHPI,DGAR,GUUG,HRAG,JPLM,KOKB \
  --day 2019-097 --span 72h --interval 300 --systems G --out "$tmp/sim" > "$tmp/sim.log" 2>&1 || { cat "$tmp/sim.log"; fail "simulate"; }
out="$tmp/out"
cat > "$tmp/campaign.yaml" <<YAML
first: 2019-098
last: 2019-099
data: "$data"
job: pod
pod_obs: "$tmp/sim/obs"
pod_apriori: "$tmp/sim/apriori/SIM0MGXAPR_2019{doy}0000_01D_15M_ORB.SP3"
pod_reference: "$wum/WUM0MGXFIN_{year}{doy}0000_01D_15M_ORB.SP3"
pod_args: "--stations $sinex --systems G --interval 900"
out: "$out"
arc: 30h
sats: all
michi: "$michi"
threads: 1
overlap: auto
YAML
run() {  # run LABEL args...: the wrapper, its full log kept as $tmp/LABEL.log
  local label="$1"; shift
  echo "== $label"
  local rc=0
  "$repo/scripts/campaign.sh" --config "$tmp/campaign.yaml" --cores 2 "$@" || rc=$?
  if [ "$rc" != 0 ]; then tail -5 "$out"/2019/*/day.log 2>/dev/null; fail "$label: campaign.sh exit $rc"; fi
  cp "$(ls -t "$out"/logs/campaign-*.log | head -1)" "$tmp/$label.log"
}
t0=$(date +%s)
run first
t1=$(date +%s)
/usr/bin/env python3 - "$out" <<'PY' || fail "summary figures"
import json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
assert s["complete"], "summary not complete"
assert [d["day"] for d in s["days"]] == ["2019-098", "2019-099"], s["days"]
for d in s["days"]:
    assert d["status"] == "done", d
    assert d["gps_fits"] >= 25, d
    g = d["gps_median_rms_3d_m"]
    assert 0.005 < g < 1.0, "GPS product vs WUM %s m" % g
    print("day %s: GPS median 3D vs WUM %.3f m" % (d["day"], g))
# Day 099 started from day 098's arc and reported the overlap itself (michi pod --previous).
f = json.load(open(os.path.join(out, "2019", "099", "fit.json")))
assert f["job"] == "pod" and f["pod"]["overlap"]["window"]["start"] == "2019-04-08T21:00:00", f["pod"]["overlap"]
log = open(os.path.join(out, "2019", "099", "day.log")).read()
assert "--apriori " + os.path.join(out, "2019", "098", "arc.sp3") in log, "day 099: a priori not day 098's arc"
# WUM has no G32 on 2019-099: in day 098's arc (the a priori) it is seen 3 h only and left out.
w = [x for x in f["pod"]["warnings"] if x.startswith("G32: left out: observed over")]
assert w, f["pod"]["warnings"]
assert [p["days"] for p in s["overlaps"]] == ["2019-098/2019-099"], s["overlaps"]
p = s["overlaps"][0]
assert p["status"] == "done" and p["gps_overlaps"] >= 25, p
assert 1e-3 < p["gps_median_rms_3d_m"] < 2.0, "overlap %s" % p
print("overlap 098/099: GPS median 3D %.3f m over %d satellites" % (p["gps_median_rms_3d_m"], p["gps_overlaps"]))
PY
# scripts/overlap-report.py (Fig. 14 side by side): with one pair, each satellite's pooled RMS
# is that pair's RMS of the overlap file, and the GPS median the median of those.
/usr/bin/env python3 "$repo/scripts/overlap-report.py" --json "$tmp/overlap-report.json" A="$out" B="$out" \
  > "$tmp/overlap-report.md" || fail "overlap-report.py"
/usr/bin/env python3 - "$out" "$tmp/overlap-report.json" <<'PY' || fail "overlap-report figures"
import glob, json, math, os, statistics, sys
pair = json.load(open(glob.glob(os.path.join(sys.argv[1], "overlaps", "*.json"))[0]))
rep = json.load(open(sys.argv[2]))
assert list(rep) == ["A", "B"] and rep["A"]["pairs"] == 1, list(rep)
r3 = []
for s in pair["satellites"]:
    got = rep["A"]["satellites"][s["sat"]]
    for key, comp in (("rms_radial_m", "R"), ("rms_along_m", "A"), ("rms_cross_m", "C")):
        assert abs(got[comp] - 100 * s[key]) < 1e-9, (s["sat"], comp, got[comp], s[key])
    assert abs(got["median_pair_3d"] - 100 * s["rms_3d_m"]) < 1e-9, s
    if s["sat"].startswith("G"):
        r3.append(math.sqrt(s["rms_radial_m"] ** 2 + s["rms_along_m"] ** 2 + s["rms_cross_m"] ** 2))
assert abs(rep["A"]["gps_median"]["3D"] - 100 * statistics.median(r3)) < 1e-9
print("overlap-report: %d satellites as in the overlap file, GPS median 3D %.2f cm" % (len(pair["satellites"]), rep["A"]["gps_median"]["3D"]))
PY
grep -q "| GPS median |" "$tmp/overlap-report.md" || fail "overlap-report table: no GPS row"
before="$(stat -c '%n %Y' "$out"/2019/098/*.json "$out"/2019/098/*.sp3)"
rm -rf "$out/2019/099"
sleep 1
run rerun
jobs="$(sed -n 's/^Job [0-9]*: //p' "$tmp/rerun.log" | sed 's/:.*//' | sort | tr '\n' ';')"
expect="day 2019-099;overlap 2019-098/2019-099;report;summary;"
[ "$jobs" = "$expect" ] || fail "rerun did: '$jobs', expected '$expect'"
[ "$before" = "$(stat -c '%n %Y' "$out"/2019/098/*.json "$out"/2019/098/*.sp3)" ] || fail "rerun touched day 098"
t2=$(date +%s)
echo "PASS: first run $((t1 - t0)) s, rerun $((t2 - t1)) s"
