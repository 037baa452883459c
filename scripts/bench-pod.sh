#!/usr/bin/env bash
# Benchmark of the network POD (issue 10, acceptance 6; not a timed test): the 133-station MADOCA
# network (JAX SINEX) simulated for 2020-177 with the CODE MGEX orbits + 5 min clocks as truth
# (30 s GPS+QZSS observations; the simulation is not timed and is reused when complete), then
# `michi pod` of the day timed with /usr/bin/time -v: wall time per step (pod.json `steps`) and in
# total, peak RSS, observations and parameters, and the orbit / clock / coordinate / ZTD figures
# against the truth (acceptance 1).
#
# Usage: scripts/bench-pod.sh [michi-binary] [workdir]     (default build/michi, bench-pod/)
# Environment: MICHI_DATA (default ../shared/data), BENCH_SITES=A,B,.. (a sub-network, for a
# quick check), BENCH_POD_ARGS (extra `michi pod` arguments, e.g. "--systems G"), BENCH_SIM (the
# simulation folder, default WORKDIR/sim: another run's, to share one simulation), BENCH_APRIORI
# (sim: the perturbed SP3 that `michi simulate` writes, metres off the truth, the default; nav:
# the broadcast orbits of the day's real navigation files obs/2020_177/{ESBC,MOJN}*_MN.rnx.gz,
# as issue 10 acceptance 1 states, fitted by `michi pod` itself).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
michi="$(realpath "${1:-$root/build/michi}")"
work="${2:-$root/bench-pod}"
data="$(realpath "${MICHI_DATA:-$root/../shared/data}")"
mkdir -p "$work"
work="$(realpath "$work")"
sim="${BENCH_SIM:-$work/sim}"
out="$work/pod"
cod="$data/sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3"
snx="$data/sinex/JAX0MGXFIN_20202440000_01D_000_SOL.SNX"
[ -x /usr/bin/time ] || { echo "bench-pod: /usr/bin/time missing (apt-get install time)" >&2; exit 1; }
[ -x "$michi" ] || { echo "bench-pod: no michi binary at $michi" >&2; exit 1; }
sites=()
[ -n "${BENCH_SITES:-}" ] && sites=(--sites "$BENCH_SITES")

echo "== bench-pod: $("$michi" --version 2>/dev/null || echo michi) on $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%FT%TZ)"
echo "   binary $michi; data $data; workdir $work"
echo
sim_cmd=("$michi" --data "$data" simulate --truth-sp3 "$cod" --stations "$snx" "${sites[@]}"
         --day 2020-177 --interval 30 --systems GJ --out "$sim" --json "$sim.json")
echo "-- simulation (not timed for the benchmark):"
echo "   ${sim_cmd[*]}"
key="${sim_cmd[*]:1}"   # the arguments (the same seed gives the same files, whichever binary)
if [ -f "$sim/.complete" ] && [ "$(cat "$sim/.complete")" = "$key" ]; then
  echo "   reused (complete: $sim/.complete)"
else
  rm -rf "$sim" "$sim.json"
  start=$(date +%s.%N)
  "${sim_cmd[@]}" > "$work/simulate.log" 2>&1 || { tail -20 "$work/simulate.log"; exit 1; }
  printf '   %.0f s (log %s)\n' "$(echo "$(date +%s.%N) - $start" | bc)" "$work/simulate.log"
  echo "$key" > "$sim/.complete"
fi
nobs=$(ls "$sim/obs" | wc -l)
case "${BENCH_APRIORI:-sim}" in
  sim)
    apriori=("$sim"/apriori/*.SP3)
    echo "   $nobs observation files; a priori ${apriori[*]}"
    echo "   (the perturbed SP3 of michi simulate: truth + seeded 1-2 m / 1 mm/s initial-state error;"
    echo "   BENCH_APRIORI=nav for the real broadcast navigation files of the day)" ;;
  nav)
    apriori=("$data/obs/2020_177/ESBC00DNK_R_20201770000_01D_MN.rnx.gz" "$data/obs/2020_177/MOJN00DNK_R_20201770000_01D_MN.rnx.gz")
    echo "   $nobs observation files; a priori the real broadcast navigation files ${apriori[*]}" ;;
  *) echo "bench-pod: BENCH_APRIORI must be sim or nav" >&2; exit 1 ;;
esac
echo
# shellcheck disable=SC2206
extra=(${BENCH_POD_ARGS:-})
pod_cmd=("$michi" --data "$data" pod --day 2020-177 --obs "$sim/obs" --apriori "${apriori[@]}"
         --stations "$snx" --reference-sp3 "$cod" --reference-clk "$sim/truth/satellite_clocks.clk"
         "${extra[@]}" --out "$out")
echo "-- michi pod (timed):"
echo "   /usr/bin/time -v ${pod_cmd[*]}"
rm -rf "$out"
set +e
/usr/bin/time -v -o "$work/pod.time" "${pod_cmd[@]}" > "$work/pod.log" 2>&1
rc=$?
set -e
wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/pod.time")
rss_kb=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/pod.time")
cpu_pct=$(sed -n 's/.*Percent of CPU this job got: //p' "$work/pod.time")
echo "   exit status $rc; wall $wall; CPU $cpu_pct; peak RSS $((rss_kb / 1024)) MB (/usr/bin/time -v); log $work/pod.log"
if [ "$rc" -ne 0 ] || [ ! -f "$out/pod.json" ]; then
  echo "bench-pod: michi pod failed:" >&2
  tail -30 "$work/pod.log" >&2
  exit 1
fi
echo
python3 "$root/scripts/pod-summary.py" "$out/pod.json" --worst 5
echo
echo "-- coordinates and ZTD vs the simulation truth:"
echo "   scripts/pod-vs-truth.py $out/pod.json $sim"
python3 "$root/scripts/pod-vs-truth.py" "$out/pod.json" "$sim" --worst 5
echo
echo "-- QZSS reference: michi fit of the same truth with the same force model (dynamics.srp, as pod.srp_qzss ecom2):"
# shellcheck disable=SC2054  # the commas are one argument
fit_cmd=("$michi" --data "$data" fit "$cod" --sats J01,J02,J03 --json "$work/fit_qzss.json")
echo "   ${fit_cmd[*]}"
"${fit_cmd[@]}" > "$work/fit_qzss.log" 2>&1 || { tail -5 "$work/fit_qzss.log"; exit 1; }
grep -E '^ *[0-9]{4}-[0-9]{3} +J0' "$work/fit_qzss.log" | sed 's/^/   /'
echo "   (acceptance 1: each QZSS satellite of michi pod < 1.5 x this 3D RMS and < 8 cm)"
echo
echo "goal (issue 10, acceptance 6): michi pod < 3 min and < 4 GB on this 2-core machine"
