#!/usr/bin/env bash
# Benchmark (not a timed test): static PPP of the real ESBC day 2020-177 at 30 s, GPS, 7 deg
# mask, GRG final orbits + 30 s clocks, by `michi ppp` and by Debian RTKLIB `rnx2rtkp`
# ppp-static on the same observations and products, side by side. Prints the median wall time
# of N runs of each, their ratio, and michi's accuracy (IF phase/code RMS, position against
# RTKLIB, and against a reference JSON of an earlier michi when --reference is given), so that
# speed never silently costs accuracy (docs/performance.md).
#
#   scripts/bench-ppp.sh [--runs 3] [--build build] [--data DIR] [--out DIR] [--reference JSON]
#                        [--michi-only] [--rtklib-only]
#
# Needs: build/michi and build/tests/bench/crx_to_rinex (cmake --build build --target michi
# crx_to_rinex), rtklib (apt-get install rtklib), python3. Run it on a quiet machine: the wall
# times of a loaded one say little (the load average is printed with them).
set -euo pipefail
cd "$(dirname "$0")/.."

runs=3
build=build
data=${MICHI_DATA:-../shared/data}
out=
reference=
doMichi=1
doRtklib=1
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --reference) reference=$2; shift 2 ;;
    --michi-only) doRtklib=0; shift ;;
    --rtklib-only) doMichi=0; shift ;;
    -h|--help) sed -n 2,16p "$0"; exit 0 ;;
    *) echo "bench-ppp.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -d "$data" ] || { echo "bench-ppp.sh: no data folder $data (--data DIR)" >&2; exit 1; }
data=$(cd "$data" && pwd)
if [ -z "$out" ]; then out=$(mktemp -d /tmp/bench-ppp.XXXXXX); fi
mkdir -p "$out"
out=$(cd "$out" && pwd)

obs=$data/obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz
nav=$data/obs/2020_177/ESBC00DNK_R_20201770000_01D_MN.rnx.gz
sp3a=$data/sp3/2020_176-177/GRG0MGXFIN_20201760000_01D_15M_ORB.SP3.gz
sp3b=$data/sp3/2020_176-177/GRG0MGXFIN_20201770000_01D_15M_ORB.SP3.gz
clk=$data/sp3/2020_176-177/GRG0MGXFIN_20201770000_01D_30S_CLK.CLK.gz
atxGps=$data/antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx
atx=$data/antex/orekit_igs20-small.atx
ngs=$data/antex/ngs_abs.pcv
blq=$data/tides/OLOAD_GO.BLQ

# Wall time of a command in seconds (its output to the given log).
wall() {
  local log=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > "$log" 2>&1 || { echo "bench-ppp.sh: failed: $* (see $log)" >&2; tail -5 "$log" >&2; exit 1; }
  t1=$(date +%s.%N)
  python3 -c "print(f'{$t1 - $t0:.3f}')"
}
median() { python3 -c "import statistics,sys; print(f'{statistics.median(map(float, sys.argv[1:])):.3f}')" "$@"; }

echo "bench-ppp: ESBC 2020-177, 30 s, GPS, 7 deg mask, GRG; $runs runs each; $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "  work folder: $out"

michiMedian=
if [ "$doMichi" = 1 ]; then
  [ -x "$build/michi" ] || { echo "bench-ppp.sh: $build/michi not built" >&2; exit 1; }
  times=()
  for i in $(seq 1 "$runs"); do
    t=$(wall "$out/michi_$i.log" "$build/michi" --data "$data" ppp --obs "$obs" --sp3 "$sp3a" "$sp3b" \
        --clk "$clk" --atx "$atxGps" "$atx" "$ngs" --blq "$blq" --systems G --interval 30 \
        --elevation-mask 7 --json "$out/michi.json")
    times+=("$t")
    echo "  michi ppp run $i: $t s"
  done
  michiMedian=$(median "${times[@]}")
fi

rtkMedian=
if [ "$doRtklib" = 1 ]; then
  command -v rnx2rtkp > /dev/null || { echo "bench-ppp.sh: rnx2rtkp not found (apt-get install rtklib)" >&2; exit 1; }
  # RTKLIB reads neither CRX nor (without writing beside the shared files) gzip: plain copies.
  [ -x "$build/tests/bench/crx_to_rinex" ] || { echo "bench-ppp.sh: $build/tests/bench/crx_to_rinex not built" >&2; exit 1; }
  rtk=$out/rtklib
  mkdir -p "$rtk"
  [ -s "$rtk/esbc.rnx" ] || "$build/tests/bench/crx_to_rinex" "$obs" "$rtk/esbc.rnx"
  for f in "$nav" "$sp3a" "$sp3b" "$clk"; do
    b=$(basename "$f" .gz)
    [ -s "$rtk/$b" ] || gzip -dc "$f" > "$rtk/$b"
  done
  # The settings of tests/pod/ppp_test.cpp (docs/cli.md), at the 7 deg mask of this run.
  cat > "$rtk/ppp.conf" <<CONF
pos1-posmode       =ppp-static
pos1-frequency     =l1+l2
pos1-soltype       =forward
pos1-elmask        =7
pos1-ionoopt       =dual-freq
pos1-tropopt       =est-ztd
pos1-sateph        =precise
pos1-posopt1       =on
pos1-posopt2       =on
pos1-posopt3       =on
pos1-posopt4       =on
pos1-tidecorr      =on
pos1-navsys        =1
out-solformat      =xyz
ant1-anttype       =*
ant1-antdelu       =0.216
file-satantfile    =$atxGps
file-rcvantfile    =$ngs
CONF
  times=()
  for i in $(seq 1 "$runs"); do
    t=$(wall "$out/rtklib_$i.log" rnx2rtkp -k "$rtk/ppp.conf" -ti 30 -o "$rtk/esbc.pos" "$rtk/esbc.rnx" \
        "$rtk/$(basename "$nav" .gz)" "$rtk/$(basename "$sp3a" .gz)" "$rtk/$(basename "$sp3b" .gz)" \
        "$rtk/$(basename "$clk" .gz)")
    times+=("$t")
    echo "  rnx2rtkp run $i: $t s"
  done
  rtkMedian=$(median "${times[@]}")
fi

python3 - "$out" "${michiMedian:-}" "${rtkMedian:-}" "${reference:-}" <<'PY'
import json, math, os, sys
out, tm, tr, ref = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
print("result:")
if tm: print(f"  michi ppp   median wall time {float(tm):7.2f} s")
if tr: print(f"  rnx2rtkp    median wall time {float(tr):7.2f} s")
if tm and tr: print(f"  ratio michi / rtklib {float(tm) / float(tr):.2f}")

def enu(lat, lon, d):
    sl, cl, sp, cp = math.sin(lon), math.cos(lon), math.sin(lat), math.cos(lat)
    return (-sl * d[0] + cl * d[1],
            -sp * cl * d[0] - sp * sl * d[1] + cp * d[2],
            cp * cl * d[0] + cp * sl * d[1] + sp * d[2])

mj = os.path.join(out, "michi.json")
if tm and os.path.exists(mj):
    m = json.load(open(mj))
    lat = math.radians(m["position_geodetic"]["lat_deg"]); lon = math.radians(m["position_geodetic"]["lon_deg"])
    x = m["position_ecef_m"]
    print(f"  michi: IF phase RMS {100 * m['phase_rms_m']:.3f} cm, code RMS {m['code_rms_m']:.3f} m, "
          f"kept {100 * m['kept_fraction']:.1f} %, observations modelled {m.get('observations_modelled', '?')}")
    print(f"  michi: position {x[0]:.4f} {x[1]:.4f} {x[2]:.4f} m; timing {m.get('timing_s')}")
    pos = os.path.join(out, "rtklib", "esbc.pos")
    if tr and os.path.exists(pos):
        rows = [l.split() for l in open(pos) if l.strip() and not l.startswith("%")]
        r = [float(v) for v in rows[-1][2:5]]  # the last epoch of the forward filter
        e = enu(lat, lon, [x[i] - r[i] for i in range(3)])
        print(f"  michi - rtklib (last epoch): E {100 * e[0]:.2f} N {100 * e[1]:.2f} U {100 * e[2]:.2f} cm, "
              f"3D {100 * math.sqrt(sum(v * v for v in e)):.2f} cm")
    if ref:
        b = json.load(open(ref))
        y = b["position_ecef_m"]
        e = enu(lat, lon, [x[i] - y[i] for i in range(3)])
        print(f"  michi - reference {ref}: position E {1000 * e[0]:.4f} N {1000 * e[1]:.4f} "
              f"U {1000 * e[2]:.4f} mm; phase RMS {1000 * (m['phase_rms_m'] - b['phase_rms_m']):+.5f} mm, "
              f"code RMS {1000 * (m['code_rms_m'] - b['code_rms_m']):+.4f} mm")
PY
