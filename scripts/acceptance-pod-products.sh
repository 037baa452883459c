#!/usr/bin/env bash
# Issue 10, acceptances 2 and 3 (ESBC part): michi's POD products used on real RINEX.
#   2. static PPP (`michi ppp`, GPS, 5 min) of the real ESBC 2020-177 once with the SP3 + CLK that
#      `michi pod` wrote (POD_OUT/products/, e.g. from scripts/bench-pod.sh) and once with the
#      CODE MGEX final SP3 (its 5 min clocks): IF phase RMS of each, position difference E/N/U.
#   3. Debian rtklib `rnx2rtkp` ppp-static on the same day with michi's SP3 + CLK vs with the CODE
#      SP3: position difference E/N/U.
# Usage: scripts/acceptance-pod-products.sh [michi-binary] [POD_OUT] [workdir]
#        (defaults build/michi, bench-pod/pod, bench-pod/products-check)
# rtklib 2.4.3 quirks handled here: it reads RINEX clock 3.00, not 3.04 (a copy with the version
# line and the data records' name field rewritten: 3.04 widened it from 4 to 9 characters), takes precise orbits only from lower-case ".sp3" names, needs a navigation file
# even with precise products, and cannot read Hatanaka files without crx2rnx (the CRX is written
# as plain RINEX 3.04, GPS only, by scripts/tools/rinex_to_plain.cpp: michi's own reader + writer,
# compiled here against the build's libraries).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
michi="$(realpath "${1:-$root/build/michi}")"
pod="$(realpath "${2:-$root/bench-pod/pod}")"
work="${3:-$root/bench-pod/products-check}"
data="$(realpath "${MICHI_DATA:-$root/../shared/data}")"
mkdir -p "$work"
work="$(realpath "$work")"
build="$(dirname "$michi")"
obs="$data/obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz"
nav="$data/obs/2020_177/ESBC00DNK_R_20201770000_01D_MN.rnx.gz"
cod="$data/sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3"
atx_gps="$data/antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx"
atx=("$atx_gps" "$data/antex/orekit_igs20-small.atx" "$data/antex/ngs_abs.pcv")
blq="$data/tides/OLOAD_GO.BLQ"
msp3=$(ls "$pod"/products/*_ORB.SP3 2>/dev/null | head -1)
mclk=$(ls "$pod"/products/*_CLK.CLK 2>/dev/null | head -1)
[ -n "$msp3" ] && [ -n "$mclk" ] || { echo "acceptance-pod-products: no ORB.SP3 / CLK.CLK in $pod/products" >&2; exit 1; }

echo "== michi POD products on real RINEX: ESBC 2020-177 ($(date -u +%FT%TZ))"
echo "   products: $msp3"
echo "             $mclk"
echo
echo "-- acceptance 2: michi ppp (static, GPS, 5 min)"
ppp() {  # name, product args...
  local name=$1; shift
  local cmd=("$michi" --data "$data" ppp --obs "$obs" "$@" --atx "${atx[@]}" --blq "$blq" --systems G
             --interval 300 --static --json "$work/ppp_$name.json")
  echo "   ${cmd[*]}"
  "${cmd[@]}" > "$work/ppp_$name.log" 2>&1 || { tail -20 "$work/ppp_$name.log"; return 1; }
}
ppp michi --sp3 "$msp3" --clk "$mclk"
ppp code --sp3 "$cod"
python3 "$root/scripts/ppp-difference.py" "$work/ppp_michi.json" "michi SP3+CLK" "$work/ppp_code.json" "CODE SP3"
echo "   (acceptance 2: phase RMS < 1.2 cm, position within 2 cm)"
echo
echo "-- acceptance 3: Debian rtklib rnx2rtkp ppp-static (GPS, 5 min, forward filter, last epoch)"
command -v rnx2rtkp > /dev/null || { echo "   rnx2rtkp missing (apt-get install rtklib): skipped"; exit 0; }
rnx="$work/ESBC00DNK_R_20201770000_01D_30S_GO.rnx"
if [ ! -s "$rnx" ]; then
  tool="$work/rinex_to_plain"
  # compile flags of one michi_io source and the michi link line, from the build's ninja file
  ninja -C "$build" -t commands michi > "$work/michi.commands"
  cc=$(grep -m1 -- '-c .*src/io/rinex_obs_writer.cpp' "$work/michi.commands")
  link=$(tail -1 "$work/michi.commands")
  cc=$(echo "$cc" | sed -e "s#-o [^ ]*rinex_obs_writer.cpp.o#-o $work/rinex_to_plain.o#" \
                        -e "s#-c [^ ]*src/io/rinex_obs_writer.cpp#-c $root/scripts/tools/rinex_to_plain.cpp#" \
                        -e 's#-MD -MT [^ ]* -MF [^ ]*##')
  link=$(echo "$link" | sed -e "s#[^ ]*main.cpp.o#$work/rinex_to_plain.o#" -e "s#-o [^ ]*michi #-o $tool #" \
                            -e 's#[^ ]*CMakeFiles/michi.dir/src/app/[^ ]*\.o##g')
  (cd "$build" && eval "$cc" && eval "$link") || { echo "   could not build rinex_to_plain" >&2; exit 1; }
  "$tool" "$data/eop/leap-seconds.list" "$obs" "$rnx" G | sed 's/^/   /'
fi
clk300="$work/michi_clk_300.clk"
# RINEX clock 3.04 -> 3.00 for rtklib 2.4.3: the version line, and the data records' 9-character
# name field (3.04, A9) back to 3.00's A4; station (AR) records dropped (rtklib reads AS only).
awk 'NR == 1 { sub(/^     3\.04 /, "     3.00 ") }
     h && /^AR / { next }
     h && /^AS / { $0 = substr($0, 1, 7) " " substr($0, 14) }
     { print }
     /END OF HEADER/ { h = 1 }' "$mclk" > "$clk300"
cp "$msp3" "$work/michi_orb.sp3"
cp "$cod" "$work/cod_orb.sp3"
dh=$(sed -n 's/^ *\([-0-9.]*\) *\([-0-9.]*\) *\([-0-9.]*\) *ANTENNA: DELTA H\/E\/N/\1 \2 \3/p' "$rnx" | head -1)
read -r dH dE dN <<< "$dh"
cat > "$work/rtklib.conf" <<CONF
pos1-posmode=ppp-static
pos1-frequency=l1+2
pos1-soltype=forward
pos1-elmask=10
pos1-dynamics=off
pos1-tidecorr=on
pos1-ionoopt=dual-freq
pos1-tropopt=est-ztd
pos1-sateph=precise
pos1-posopt1=on
pos1-posopt2=on
pos1-posopt3=on
pos1-posopt4=on
pos1-navsys=1
pos2-armode=off
out-solformat=xyz
file-satantfile=$atx_gps
file-rcvantfile=$data/antex/ngs_abs.pcv
ant1-anttype=*
ant1-antdele=$dE
ant1-antdeln=$dN
ant1-antdelu=$dH
CONF
rtk() {  # name, product files...
  local name=$1; shift
  local cmd=(rnx2rtkp -k "$work/rtklib.conf" -ti 300 -o "$work/rtklib_$name.pos" "$rnx" "$nav" "$@")
  echo "   ${cmd[*]}"
  "${cmd[@]}" > "$work/rtklib_$name.log" 2>&1 || { tail -5 "$work/rtklib_$name.log"; return 1; }
}
echo "   (options: $work/rtklib.conf: ppp-static, l1+2, dual-freq IF, est-ztd, solid tide, GPS, 10 deg, posopt1-4)"
rtk michi "$work/michi_orb.sp3" "$clk300"
rtk code "$work/cod_orb.sp3"
python3 - "$work/rtklib_michi.pos" "$work/rtklib_code.pos" "$work/ppp_michi.json" "$work/ppp_code.json" <<'PY'
import json, math, sys
def last(p):
    x = None; n = 0
    for line in open(p):
        if not line.strip() or line.startswith("%"): continue
        f = line.split(); x = [float(v) for v in f[2:5]]; q = int(f[5]); n += 1
    return (x, q, n) if n else (None, 0, 0)
def enu(ref, d):
    x, y, z = ref; lon = math.atan2(y, x); lat = math.atan2(z, math.hypot(x, y) * (1 - 0.00669438))
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return (-so*d[0]+co*d[1], -sl*co*d[0]-sl*so*d[1]+cl*d[2], cl*co*d[0]+cl*so*d[1]+sl*d[2])
(a, qa, na), (b, qb, nb) = last(sys.argv[1]), last(sys.argv[2])
if a is None or b is None:
    print("   rtklib gave no solution:", sys.argv[1] if a is None else sys.argv[2]); sys.exit(1)
e, n, u = enu(b, [x - y for x, y in zip(a, b)])
print(f"   rtklib, michi SP3+CLK: {na} epochs, last Q={qa}; CODE SP3: {nb} epochs, last Q={qb}")
print(f"   rtklib position (michi products - CODE): E {e*1e3:.1f} N {n*1e3:.1f} U {u*1e3:.1f} mm, 3D {math.sqrt(e*e+n*n+u*u)*1e3:.1f} mm"
      "   (acceptance 3: within 3 cm)")
for name, pj, x in (("michi products", sys.argv[3], a), ("CODE", sys.argv[4], b)):
    m = json.load(open(pj))["position_ecef_m"]
    e, n, u = enu(x, [p - q for p, q in zip(m, x)])
    print(f"   michi ppp - rtklib, {name}: E {e*1e3:.1f} N {n*1e3:.1f} U {u*1e3:.1f} mm")
PY
