# michi campaign: reprocessing of many days with Snakemake (docs/campaign.md).
# Relative paths are relative to the repository root; {data} is the data folder.

# Days processed, inclusive: YYYY-DDD (2019-098) or a date (2019-04-08).
first: 2019-098
last: 2019-105

# Data folder: empty = $MICHI_DATA, else ../shared/data beside the repository.
data: ""

# The day's input products. Placeholders: {data} {year} {yy} {doy} {month} {dom} {gpsweek} {gpsdow}.
# A day whose file is absent is skipped (reported, not an error); for 30 h arcs the files of
# d-1 and d+1 are used when present (also outside first..last).
input: "{data}/sp3/wum_2019_097-106/WUM0MGXFIN_{year}{doy}0000_01D_15M_ORB.SP3"

# Output folder: {out}/{year}/{doy}/fit.json, fit.sp3, arc.sp3, day.log; {out}/overlaps/;
# {out}/summary.{json,txt,png}.
out: "out/campaign"

# Arc length: 24h or 30h (3 + 24 + 3 h; overlaps need 30h).
arc: 30h

# Satellites: "all" (every GPS and QZSS satellite of the file) or a list such as G01,G02,J01.
sats: all

# The michi binary: empty = build/michi of the repository (scripts/campaign.sh also looks in
# build-*/ and on PATH and passes the one it finds).
michi: ""

# Extra michi configuration (YAML over michi's embedded default), empty for none.
michi_config: ""

# Threads per day job (Snakemake's threads: and OMP_NUM_THREADS of the job).
threads: 1

# The per-day command. Placeholders: {michi} {michi_opts} (--data, --config) {inputs} (files of
# d-1, d, d+1 that exist) {input} (the day's file) {day} (YYYY-DDD) {arc} {sats} {threads} and
# the outputs {json} {sp3} {arc_sp3}. It must write its outputs atomically (michi does).
# The network POD will replace `fit` here with the same shape.
day_command: "{michi} {michi_opts} fit {inputs} --day {day} --arc {arc} --sats {sats} --json {json} --sp3-out {sp3} --sp3-arc-out {arc_sp3}"

# The daily job: "fit" (day_command: michi fit of the input products) or "pod" (the network POD:
# michi pod of the day's RINEX with the keys pod_*; campaign/scripts/pod_day.py). With pod, `input`
# and `day_command` are not used; the previous day's arc (when that day is in the campaign) is the
# a priori, so the days run in order, and the overlaps use the 30 h arcs of michi pod.
job: fit

# pod: the RINEX observation folder of a day (placeholders as input); a day without it is
# skipped. For 30 h arcs the folders of d-1 and d+1 are given too when they exist (one folder
# for every day, e.g. files spanning many days, is given once).
pod_obs: "{data}/obs/{year}_{doy}"

# pod: the a priori of a day whose previous day is not in the campaign: SP3 or RINEX navigation
# files (placeholders; several separated by blanks; absent ones are left out).
pod_apriori: "{data}/nav/BRDC00IGS_R_{year}{doy}0000_01D_MN.rnx.gz"

# pod: reference orbits of the day (placeholders; empty: none) for the figures of the summary
# (michi pod --reference-sp3); without it the summary has the overlaps only.
pod_reference: ""

# pod: more michi pod arguments, e.g. "--stations FILE --systems G --interval 300".
pod_args: ""

# Overlaps of consecutive days (30 h arcs only): "compare" = michi compare of the two arc SP3
# files; "python" = campaign/scripts/overlap.py; "auto" = compare if the binary has it.
overlap: auto

# Slurm (profile campaign/profiles/slurm): per-job resources.
slurm:
  partition: normal
  time_min: 60
  mem_mb: 4000
