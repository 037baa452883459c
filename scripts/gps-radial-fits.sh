#!/usr/bin/env bash
# GPS radial force model check (issue 12, "GPS too"; docs/gps-force-model.md): 24 h ECOM2 fits
# of every GPS satellite on every CODE and WUM day of the shared SP3 data, in variants of the
# radial a priori models, each with and without one estimated constant radial acceleration per
# satellite and day (--const-radial). Writes one fit JSON per variant and set; tabulate with
#   /usr/bin/python3 scripts/gps-radial-table.py OUTDIR [--plot OUT.png]
#
#   scripts/gps-radial-fits.sh [MICHI] [OUTDIR]
#     MICHI   the michi binary (default build/michi)
#     OUTDIR  default out/gps-radial
#   GPS_SETS="wum2019 ..." (default all five), GPS_VARIANTS="plate boxwing ..." (default all),
#   GPS_REFIT=1 refits what exists.
# Variants (the dynamics keys they set):
#   none      antenna_thrust false, earth_radiation false
#   plate     earth_radiation_surfaces earth_facing_plate (michi before issue 12)
#   boxwing   earth_radiation_surfaces boxwing (the default)
# and each with "_const": dynamics.constant_radial true; "_eop" (after it, e.g. boxwing_const_eop):
# the pole, its rates and LOD of the SP3's own frame estimated (michi fit --estimate-eop).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
michi="${1:-$here/build/michi}"
out="${2:-$here/out/gps-radial}"
data="${MICHI_DATA:-$here/../shared/data}"
sp3="$data/sp3"
mkdir -p "$out"

# shellcheck source=scripts/mgex-days.sh
source "$here/scripts/mgex-days.sh"

variant_config() {  # $1 variant without _const -> YAML of its dynamics keys
  case "$1" in
    none) printf 'dynamics:\n  antenna_thrust: false\n  earth_radiation: false\n' ;;
    plate) printf 'dynamics:\n  earth_radiation_surfaces: earth_facing_plate\n' ;;
    boxwing) printf 'dynamics:\n  earth_radiation_surfaces: boxwing\n' ;;
    *) echo "unknown variant $1" >&2; exit 2 ;;
  esac
}

gps_sats() {  # the GPS PRNs of the SP3 files (header '+' lines; head closes the pipe early)
  for f in "$@"; do
    { case "$f" in *.gz) zcat "$f" ;; *) cat "$f" ;; esac | head -40 | grep '^+ ' |
      grep -o 'G[0-9][0-9]'; } || true
  done | sort -u | paste -sd, -
}

for variant in ${GPS_VARIANTS:-plate plate_const boxwing boxwing_const none_const}; do
  base="${variant%%_*}"
  cfg="$out/config_$base.yaml"
  variant_config "$base" > "$cfg"
  flags=()
  [[ "$variant" == *_const* ]] && flags+=(--const-radial)
  [[ "$variant" == *_eop* ]] && flags+=(--estimate-eop)
  for set in ${GPS_SETS:-cod2020 cod2021a cod2021b wum2020 wum2019}; do
    json="$out/fit_${set}_${variant}.json"
    if [[ -s "$json" && -z "${GPS_REFIT:-}" ]]; then echo "have $json"; continue; fi
    # shellcheck disable=SC2086
    files=(${sets[$set]})
    sats="$(gps_sats "${files[@]}")"
    echo "== $set $variant (${#files[@]} days)"
    nice "$michi" --config "$cfg" fit "${files[@]}" --sats "$sats" --srp ecom2 --arc 24h \
      "${flags[@]}" --json "$json" | tail -2
  done
done
