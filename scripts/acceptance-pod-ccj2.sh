#!/usr/bin/env bash
# Issue 10, acceptance 2 (CCJ2 part): the 133-station JAX network simulated for 2021-210 with
# CODE's COM21684.EPH (orbits + 5 min clocks, GPS + QZSS) as the truth, processed by `michi pod`
# (GPS + QZSS, 5 min, fixed ambiguities, a priori the simulation's perturbed SP3); then static
# PPP of the real CCJ2 hour of 2021-07-29 (`obs/2021_210/ccj22100.21o`, GPS + QZSS, 30 s) once
# with michi's SP3 + CLK and once with COM21684.EPH: IF phase RMS per system, position
# difference E/N/U. Printed: the POD against the truth, the two PPPs, the difference.
# Usage: scripts/acceptance-pod-ccj2.sh [michi-binary] [workdir]   (default build/michi, bench-ccj2/)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
michi="$(realpath "${1:-$root/build/michi}")"
work="${2:-$root/bench-ccj2}"
data="$(realpath "${MICHI_DATA:-$root/../shared/data}")"
mkdir -p "$work"
work="$(realpath "$work")"
eph="$data/sp3/code_mgex_2021_207-211/COM21684.EPH"
snx="$data/sinex/JAX0MGXFIN_20202440000_01D_000_SOL.SNX"
obs="$data/obs/2021_210/ccj22100.21o"
atx=("$data/antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx" "$data/antex/orekit_igs20-small.atx")
blq="$data/tides/OLOAD_GO.BLQ"
for f in "$eph" "$snx" "$obs"; do [ -f "$f" ] || { echo "acceptance-pod-ccj2: $f is missing" >&2; exit 1; }; done
echo "== acceptance 2, CCJ2 part: $("$michi" --version), $(nproc) cores, $(date -u +%FT%TZ)"

sim="$work/sim"
if [ ! -f "$sim/.complete" ]; then
  rm -rf "$sim"
  cmd=("$michi" --data "$data" simulate --truth-sp3 "$eph" --stations "$snx" --day 2021-210 --interval 300
       --systems GJ --out "$sim")
  echo "-- simulation: ${cmd[*]}"
  "${cmd[@]}" > "$work/sim.log" 2>&1 || { tail -20 "$work/sim.log"; exit 1; }
  touch "$sim/.complete"
fi
echo "   $(ls "$sim/obs" | wc -l) stations"

pod="$work/pod"
cmd=("$michi" --data "$data" pod --day 2021-210 --obs "$sim/obs" --apriori "$sim/apriori/$(basename "$eph")"
     --stations "$snx" --reference-sp3 "$eph" --reference-clk "$sim/truth/satellite_clocks.clk"
     --systems GJ --ambiguities fixed --out "$pod")
echo "-- michi pod: ${cmd[*]}"
start=$(date +%s)
"${cmd[@]}" > "$work/pod.log" 2>&1 || { tail -20 "$work/pod.log"; exit 1; }
echo "   $(( $(date +%s) - start )) s"
grep -h "^orbits vs reference\|^satellite clocks vs\|^ambiguities:" "$work/pod.log" | sed 's/^/   /'
msp3=$(ls "$pod"/products/*_ORB.SP3 | head -1)
mclk=$(ls "$pod"/products/*_CLK.CLK | head -1)

ppp() {  # name, product args...
  local name=$1; shift
  local c=("$michi" --data "$data" ppp --obs "$obs" "$@" --atx "${atx[@]}" --blq "$blq" --systems GJ
           --interval 30 --elevation-mask 7 --static --json "$work/ppp_$name.json")
  echo "-- ${c[*]}"
  "${c[@]}" > "$work/ppp_$name.log" 2>&1 || { tail -20 "$work/ppp_$name.log"; return 1; }
}
ppp michi --sp3 "$msp3" --clk "$mclk"
ppp code --sp3 "$eph"
python3 "$root/scripts/ppp-difference.py" "$work/ppp_michi.json" "michi SP3+CLK" "$work/ppp_code.json" "CODE EPH"
