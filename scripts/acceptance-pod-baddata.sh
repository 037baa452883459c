#!/usr/bin/env bash
# Issue 10, acceptance 5 (bad data): the day of acceptance 1 (the 133-station JAX network
# simulated for 2020-177, truth = CODE MGEX orbits + 5 min clocks, 30 s GPS+QZSS) once clean and
# once with the same seed and injected events: 1 % gross code outliers, 20 cycle slips per
# station, 2 receiver clock jumps (1 ms) per station, plus one corrupt RINEX file and one station
# taken out of the SINEX. The simulator draws its events from a stream of their own
# (sim/station_simulation.cpp), so the bad files are the clean files plus the events.
# Both PODs run; printed: the orbit difference bad - clean per satellite (michi compare, no
# Helmert) and its median, the stations left out or a priori loose and why, and the events the
# preprocessing found against those injected (found = bad count - clean count).
#
# Usage: scripts/acceptance-pod-baddata.sh [michi-binary] [workdir]   (default build/michi, bench-baddata/)
# Environment: MICHI_DATA (default ../shared/data); BADDATA_CLEAN_SIM (a clean simulation to
# reuse, e.g. the one of scripts/bench-pod.sh; it is checked: one station is simulated again and
# must be byte-identical, else the clean network is simulated again); BADDATA_POD_ARGS (extra
# `michi pod` arguments, default "--systems G": GPS only, GPS+QZSS takes twice as long);
# BADDATA_CLEAN_POD (a finished clean POD folder of the same arguments to reuse); BADDATA_CONFIG
# (a configuration file for both PODs, e.g. pod: {stations_not_in_sinex: leave_out}).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
michi="$(realpath "${1:-$root/build/michi}")"
work="${2:-$root/bench-baddata}"
data="$(realpath "${MICHI_DATA:-$root/../shared/data}")"
mkdir -p "$work"
work="$(realpath "$work")"
cod="$data/sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3"
snx="$data/sinex/JAX0MGXFIN_20202440000_01D_000_SOL.SNX"
pod_args=(${BADDATA_POD_ARGS:---systems G})
corrupt_site=ALIC      # its RINEX header is broken: unreadable, reported, left out
nosinex_site=BILB      # renamed in a copy of the SINEX: no a priori coordinate
echo "== acceptance 5 (bad data): $("$michi" --version 2>/dev/null || echo michi), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%FT%TZ)"
echo "   binary $michi; workdir $work; michi pod ${pod_args[*]}"

sim_args=(--data "$data" simulate --truth-sp3 "$cod" --stations "$snx" --day 2020-177 --interval 30 --systems GJ)
bad_events=(--outlier-rate 0.01 --slips-per-station 20 --clock-jumps 2)

# The clean simulation: reused when one station simulated again is byte-identical.
clean="${BADDATA_CLEAN_SIM:-$work/sim-clean}"
reuse=no
if [ -d "$clean/obs" ] && [ "$(ls "$clean/obs" | wc -l)" -ge 133 ]; then
  rm -rf "$work/check"
  "$michi" "${sim_args[@]}" --sites ABPO --out "$work/check" > "$work/check.log" 2>&1
  if cmp -s "$work/check/obs/ABPO00XXX_S_20201770000_01D_30S_MO.rnx" "$clean/obs/ABPO00XXX_S_20201770000_01D_30S_MO.rnx"; then
    reuse=yes
  fi
fi
echo "-- clean simulation: $clean (reused: $reuse; ABPO simulated again is byte-identical: $reuse)"
if [ "$reuse" = no ]; then
  clean="$work/sim-clean"
  rm -rf "$clean"
  "$michi" "${sim_args[@]}" --out "$clean" > "$work/sim-clean.log" 2>&1
fi
bad="$work/sim-bad"
if [ ! -f "$bad/.complete" ]; then
  rm -rf "$bad"
  echo "-- bad simulation: michi ${sim_args[*]} ${bad_events[*]} --out $bad"
  start=$(date +%s)
  nice "$michi" "${sim_args[@]}" "${bad_events[@]}" --out "$bad" --json "$work/sim-bad.json" > "$work/sim-bad.log" 2>&1
  echo "   $(( $(date +%s) - start )) s"
  # The corrupt file: its first line (RINEX VERSION / TYPE) garbled.
  f="$bad/obs/${corrupt_site}00XXX_S_20201770000_01D_30S_MO.rnx"
  sed -i '1s/.*/this is not a RINEX header line/' "$f"
  touch "$bad/.complete"
else
  echo "-- bad simulation: reused $bad"
fi
# The SINEX without one station: its code renamed (the file stays a consistent SINEX).
sed "/^ /s/ ${nosinex_site} / XQXQ /" "$snx" > "$work/without_${nosinex_site}.snx"

run_pod() {  # name obs-dir sinex
  local out="$work/pod-$1"
  if [ -f "$out/pod.json" ] && [ -f "$out/.complete" ]; then echo "-- pod $1: reused $out"; return; fi
  rm -rf "$out"
  local cmd=("$michi" --data "$data" ${BADDATA_CONFIG:+--config "$BADDATA_CONFIG"} pod --day 2020-177 --obs "$2" --apriori "$clean"/apriori/*.SP3
             --stations "$3" --reference-sp3 "$cod" --reference-clk "$clean/truth/satellite_clocks.clk"
             "${pod_args[@]}" --out "$out")
  echo "-- pod $1: ${cmd[*]}"
  local start=$(date +%s)
  nice /usr/bin/time -v -o "$work/pod-$1.time" "${cmd[@]}" > "$work/pod-$1.log" 2>&1 || { tail -20 "$work/pod-$1.log"; exit 1; }
  echo "   $(( $(date +%s) - start )) s, peak RSS $(( $(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/pod-$1.time") / 1024 )) MB"
  touch "$out/.complete"
}
if [ -n "${BADDATA_CLEAN_POD:-}" ]; then
  mkdir -p "$work/pod-clean" && cp -r "$BADDATA_CLEAN_POD"/. "$work/pod-clean/" && touch "$work/pod-clean/.complete"
fi
run_pod clean "$clean/obs" "$snx"
# The bad run's a priori orbits are the clean run's (the same perturbed SP3 of the same seed).
run_pod bad "$bad/obs" "$work/without_${nosinex_site}.snx"

sp3() { ls "$work/pod-$1/products/"*_ORB.SP3; }
"$michi" --data "$data" compare --a "$(sp3 clean)" --b "$(sp3 bad)" --json "$work/compare.json" > "$work/compare.log" 2>&1
python3 - "$work" "$clean" "$bad" "$corrupt_site" "$nosinex_site" <<'EOF'
import json, sys, statistics, collections
work, clean, bad, corrupt, nosinex = sys.argv[1:]
c = json.load(open(f"{work}/compare.json"))
print("\n-- orbits, bad - clean (michi compare, no Helmert), per satellite 3D RMS (mm):")
rows = sorted(c["satellites"], key=lambda s: s["sat"])
for i in range(0, len(rows), 8):
    print("   " + "  ".join(f"{s['sat']} {1e3 * s['rms3d_m']:5.2f}" for s in rows[i:i + 8]))
rms = [s["rms3d_m"] for s in rows]
print(f"   median {1e3 * statistics.median(rms):.2f} mm, max {1e3 * max(rms):.2f} mm ({len(rms)} satellites;"
      f" R/A/C pooled {1e3 * c['overall']['radial_m']:.2f} / {1e3 * c['overall']['along_m']:.2f} / {1e3 * c['overall']['cross_m']:.2f} mm)"
      "   goal < 5 mm")
pc, pb = json.load(open(f"{work}/pod-clean/pod.json")), json.load(open(f"{work}/pod-bad/pod.json"))
print("\n-- stations of the bad run left out or without SINEX a priori:")
for s in pb["stations"]:
    if not s["used"]:
        print(f"   {s['station']}: left out: {s['reason']}")
    elif s["apriori_source"] != "sinex":
        d = s["difference_to_apriori_m"]
        print(f"   {s['station']}: used, a priori from the {s['apriori_source']} (loose), estimate - a priori"
              f" E/N/U {100 * d['east']:.1f} / {100 * d['north']:.1f} / {100 * d['up']:.1f} cm")
for w in pb["warnings"]:
    if corrupt in w or nosinex in w: print(f"   warning: {w}")
used = lambda p: sum(1 for s in p["stations"] if s["used"])
print(f"   stations used: clean {used(pc)}, bad {used(pb)}")
# Events: injected (truth/events.json) vs found (bad - clean preprocessing and screening counts).
ev = collections.Counter(e["type"] for e in json.load(open(f"{bad}/truth/events.json"))
                         if not e["station"].startswith(corrupt))
def totals(p):
    t = collections.Counter()
    for s in p["stations"]:
        if not s["used"] or s["station"].startswith(corrupt): continue
        for k, v in s.get("preprocessing", {}).items(): t[k] += v
        for k, v in s.get("rejected", {}).items(): t["screening: " + k] += v
    return t
tc, tb = totals(pc), totals(pb)
print("\n-- events (without the corrupt station): injected vs found by the preprocessing (bad - clean counts)")
print(f"   slips injected {ev['slip']}, clock jumps {ev['clock_jump']}, code outliers {ev['outlier']}")
for k in sorted(set(tc) | set(tb)):
    print(f"   {k:32s} clean {tc[k]:8d}  bad {tb[k]:8d}  difference {tb[k] - tc[k]:8d}")
for name, p in (("clean", pc), ("bad", pb)):
    g = p["validation"]["orbits"]["per_system"].get("GPS", {})
    print(f"   {name}: GPS median 3D RMS vs truth {100 * g.get('median_rms_3d_m', float('nan')):.2f} cm,"
          f" sigma0 {p['sigma0']:.3f}, {p['observations']} observations, steps "
          + ", ".join(f"{s['name']} {s['seconds']:.0f} s" for s in p["steps"]))
EOF
