#!/usr/bin/env bash
# The main job on the embedded default configuration: set-up, build, then the most complete
# real jobs michi has today: fitting the dynamic model (with the QZSS a priori PCGT SRP + TRP) to
# a day of real precise orbits, and a static PPP of a real station day (see README). Usage: scripts/run.sh [--data DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh --target michi
michi=build/michi
data_args=("$@")
data="${MICHI_DATA:-../shared/data}"
[ "${1:-}" = "--data" ] && data="$2"

echo "== michi $($michi --version): main job on $data"
echo
echo "-- the inputs of the default configuration, read whole:"
$michi "${data_args[@]}" inspect \
  "$data/eop/leap-seconds.list" "$data/eop/finals.all.iau2000.txt" "$data/eop/finals2000A" \
  "$data/eop/EOP_C04_14.62-NOW.IAU2000A.txt" "$data/eop/eopc04_20.2022-now.csv" \
  "$data/eop/igr22260.erp" "$data/jpl_ephem/de405_2014-12_2027-01/lnxp2015.405"
echo
echo "-- the first epoch of the QZSS test day 2020-06-25 (CODE MGEX, ESBC):"
$michi "${data_args[@]}" time 2020-06-25T00:00:00 --scale gpst
echo
$michi "${data_args[@]}" eop 2020-06-25T00:00:00 --scale gpst
echo
for body in sun moon venus jupiter; do
  $michi "${data_args[@]}" ephem 2020-06-25T00:00:00 "$body" --scale gpst
done
echo
echo "-- the dynamic model fitted to a real day of precise orbits (WUM MGEX final, 2019-04-07):"
mkdir -p out
$michi "${data_args[@]}" fit "$data/sp3/wum_2019_097-106/WUM0MGXFIN_20190970000_01D_15M_ORB.SP3" \
  --json out/fit_2019-097.json --sp3-out out/fit_2019-097.sp3
echo
echo "-- QZSS with the paper's hybrid model (a priori PCGT SRP + TRP, 5 ECOM parameters):"
$michi "${data_args[@]}" fit "$data/sp3/wum_2019_097-106/WUM0MGXFIN_20190970000_01D_15M_ORB.SP3" \
  --sats J01,J02,J03 --srp apriori+ecom5 --json out/fit_2019-097_qzss_apriori.json \
  --beta-report out/beta_2019-097.json
echo
echo "-- static PPP, ESBC 2020-06-25 (GRG final orbits + 30 s clocks, GPS):"
d177="$data/sp3/2020_176-177"
$michi "${data_args[@]}" ppp --obs "$data/obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz" \
  --sp3 "$d177/GRG0MGXFIN_20201760000_01D_15M_ORB.SP3.gz" "$d177/GRG0MGXFIN_20201770000_01D_15M_ORB.SP3.gz" \
  --clk "$d177/GRG0MGXFIN_20201770000_01D_30S_CLK.CLK.gz" \
  --atx "$data/antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx" \
        "$data/antex/orekit_igs20-small.atx" "$data/antex/ngs_abs.pcv" \
  --blq "$data/tides/OLOAD_GO.BLQ" --systems G \
  --json out/ppp_esbc_2020-177.json --residuals out/ppp_esbc_2020-177_residuals.txt
echo
echo "-- orbit comparison GRG vs CODE, 2020-06-25 (RAC, Helmert removed), and GRG clock linear fits:"
$michi "${data_args[@]}" compare --a "$d177/GRG0MGXFIN_20201770000_01D_15M_ORB.SP3.gz" \
  --b "$d177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3" --helmert --json out/compare_grg_cod_2020-177.json
$michi "${data_args[@]}" clocks "$d177/GRG0MGXFIN_20201770000_01D_30S_CLK.CLK.gz" \
  --json out/clocks_grg_2020-177.json
echo
echo "-- SLR residuals, LAGEOS-2 normal points 2016-02-13 against the SGF prediction (CPF):"
slr="$data/slr"
$michi "${data_args[@]}" slr --crd "$slr/lageos2_20160214.npt" --cpf "$slr/lageos2_cpf_160213_5441.sgf" \
  --stations "$slr/SLRF2014_POS+VEL_2030.0_200428.snx" --eccentricities "$slr/ecc_une.snx" \
  --fit bias+time --max-residual 5 --json out/slr_lageos2_2016-044.json
echo
echo "figures: out/fit_2019-097.json, out/fit_2019-097_qzss_apriori.json, out/beta_2019-097.json,"
echo "         out/ppp_esbc_2020-177.json, out/compare_grg_cod_2020-177.json, out/clocks_grg_2020-177.json,"
echo "         out/slr_lageos2_2016-044.json; fitted orbits: out/fit_2019-097.sp3"
echo
echo "-- the network POD of the real 2016-02-13 network (20 IGS stations, GPS, 24 h at 5 min; a priori:"
echo "   ESA's product of 2016-02-12 fitted and propagated, and on a 48 h long arc its positions observing the"
echo "   orbit over 2016-02-12), compared with ESA's final orbits of the day:"
esa="$data/sp3/esa_2016_043-044"
$michi "${data_args[@]}" pod --day 2016-044 --obs "$data/obs/2016_044_fullday" "$data/obs/2016_044_orekit" \
  --apriori "$esa/esa18835.sp3" --long-arc 24 --systems G --reference-sp3 "$esa/esa18836.sp3" --out out/pod_2016-044 2> out/pod_2016-044.log
echo "POD: out/pod_2016-044/pod.json, products out/pod_2016-044/products/, log out/pod_2016-044.log"
echo
echo "-- the day page of the POD (michi report: one self-contained HTML page, no network needed),"
echo "   with the LAGEOS-2 SLR residuals of the day:"
$michi "${data_args[@]}" report --day out/pod_2016-044 --slr out/slr_lageos2_2016-044.json --out out/report_2016-044.html
echo "report: out/report_2016-044.html"
