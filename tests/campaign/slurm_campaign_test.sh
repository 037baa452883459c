#!/usr/bin/env bash
# Campaign.SlurmOneNode: the 3-day campaign of campaign_test.sh (2019-098..100 of the WUM MGEX
# finals, 30 h arcs, G01 G05 G12 J01, `michi fit` as the daily job) run once locally and once
# through campaign/profiles/slurm on a real one-node Slurm that scripts/slurm-local.sh starts
# (munge + slurmctld + slurmd on localhost, in a temporary state folder, private ports) and stops
# again. Checks that the three day jobs went through sbatch (job outputs in <out>/slurm/, the
# controller's allocations in its log) and that both runs give the same products: the SP3 files
# equal byte for byte, fit.json and summary.json equal in every figure.
# Usage: slurm_campaign_test.sh MICHI_BINARY    Exit 77 = skipped (CTest SKIP_RETURN_CODE), with
# the reason: snakemake, slurm-wlm or munge missing, data absent, or the daemons cannot start here
# (e.g. a container without the privileges they need).
set -euo pipefail
michi="$1"
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
data="${MICHI_DATA:-$repo/../shared/data}"
name=Campaign.SlurmOneNode
skip() { echo "$name: skipped: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
command -v snakemake >/dev/null || skip "snakemake not found (scripts/setup.sh installs it)"
for b in slurmctld slurmd sbatch sinfo munged; do
  command -v "$b" >/dev/null || skip "$b not found (Debian slurm-wlm and munge; scripts/setup.sh installs them)"
done
for doy in 097 098 099 100 101; do
  f="$data/sp3/wum_2019_097-106/WUM0MGXFIN_2019${doy}0000_01D_15M_ORB.SP3"
  [ -f "$f" ] || skip "$f absent (real data in ../shared/data)"
done
[ -x "$michi" ] || fail "no michi binary $michi"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/michi-slurm-test.XXXXXX")"
export MICHI_SLURM_DIR="$tmp/slurm"
# Private ports (two consecutive), so that two runs of this test or a site Slurm do not collide.
export MICHI_SLURM_PORT=$((17000 + 2 * ($$ % 1000)))
cleanup() {
  "$repo/scripts/slurm-local.sh" stop >/dev/null 2>&1 || true
  [ -n "${MICHI_KEEP_TMP:-}" ] || rm -rf "$tmp"
}
trap cleanup EXIT
t0=$(date +%s)
if ! start_log="$(timeout 90 "$repo/scripts/slurm-local.sh" start 2>&1)"; then
  echo "$start_log"
  skip "the Slurm daemons cannot start here: $(echo "$start_log" | grep 'slurm-local:' | tail -1)"
fi
echo "$start_log"
eval "$("$repo/scripts/slurm-local.sh" env)"
# A trivial job first: daemons that start but cannot launch jobs here (no privileges to fork
# and set up the job's user) are a skip with slurmd's reason, not a campaign that waits forever.
if ! probe="$(cd "$tmp" && timeout 60 sbatch --wait --quiet --time=1 --output="$tmp/probe.out" --wrap 'echo probe-ok' 2>&1)" \
   || ! grep -q probe-ok "$tmp/probe.out" 2>/dev/null; then
  echo "$probe"; tail -5 "$MICHI_SLURM_DIR/log/slurmd.log" 2>/dev/null || true
  skip "the one-node Slurm started but cannot run a job here (sbatch --wait: ${probe:-no output})"
fi
t1=$(date +%s)

config() {  # config OUT: the campaign configuration of campaign_test.sh into OUT
  cat > "$tmp/$(basename "$1").yaml" <<YAML
first: 2019-098
last: 2019-100
data: "$data"
input: "{data}/sp3/wum_2019_097-106/WUM0MGXFIN_{year}{doy}0000_01D_15M_ORB.SP3"
out: "$1"
arc: 30h
sats: G01,G05,G12,J01
michi: "$michi"
threads: 1
overlap: auto
slurm:
  partition: normal
  time_min: 10
  mem_mb: 2000
YAML
}
config "$tmp/local"
config "$tmp/slurm-run"
echo "== local"
"$repo/scripts/campaign.sh" --config "$tmp/local.yaml" --cores 2 || fail "local campaign: exit $?"
t2=$(date +%s)
echo "== slurm"
# latency-wait 5: outputs are on this machine's own file system.
"$repo/scripts/campaign.sh" --config "$tmp/slurm-run.yaml" --profile slurm --latency-wait 5 \
  || { tail -20 "$MICHI_SLURM_DIR"/log/slurmctld.log; fail "slurm campaign: exit $?"; }
t3=$(date +%s)

# The day jobs went through Slurm: one sbatch output per day, allocations in the controller log.
n_out=$(ls "$tmp/slurm-run/slurm/" 2>/dev/null | grep -c '^michi-day-' || true)
[ "$n_out" = 3 ] || fail "expected 3 sbatch job outputs of day jobs in $tmp/slurm-run/slurm, found $n_out"
n_alloc=$(grep -c 'sched: Allocate JobId=' "$MICHI_SLURM_DIR/log/slurmctld.log" || true)
[ "$n_alloc" -ge 3 ] || fail "slurmctld allocated $n_alloc jobs, expected at least 3"
n_done=$(grep -Ec '_job_complete: JobId=[0-9]+ done' "$MICHI_SLURM_DIR/log/slurmctld.log" || true)
[ "$n_done" -ge 3 ] || fail "slurmctld completed $n_done jobs, expected at least 3"

# The same products.
for d in 098 099 100; do
  for f in fit.sp3 arc.sp3; do
    cmp -s "$tmp/local/2019/$d/$f" "$tmp/slurm-run/2019/$d/$f" || fail "2019/$d/$f differs between local and slurm"
  done
done
/usr/bin/env python3 - "$tmp/local" "$tmp/slurm-run" <<'PY' || fail "figures differ between local and slurm"
import json, os, sys
a, b = sys.argv[1], sys.argv[2]
def numbers(x, path=""):
    """Every number of a JSON document by its path, except timings and paths."""
    out = {}
    if isinstance(x, dict):
        for k, v in x.items():
            if any(s in k for s in ("time", "seconds", "elapsed", "path", "file", "created")):
                continue
            out.update(numbers(v, path + "/" + k))
    elif isinstance(x, list):
        for i, v in enumerate(x):
            out.update(numbers(v, path + "/%d" % i))
    elif isinstance(x, (int, float)) and not isinstance(x, bool):
        out[path] = x
    elif isinstance(x, str) and path.endswith("status"):
        out[path] = x
    return out
compared = 0
for rel in ["summary.json"] + ["2019/%s/fit.json" % d for d in ("098", "099", "100")]:
    na = numbers(json.load(open(os.path.join(a, rel))))
    nb = numbers(json.load(open(os.path.join(b, rel))))
    assert na.keys() == nb.keys(), (rel, sorted(set(na) ^ set(nb))[:5])
    diff = [k for k in na if na[k] != nb[k]]
    assert not diff, (rel, [(k, na[k], nb[k]) for k in diff[:5]])
    compared += len(na)
s = json.load(open(os.path.join(b, "summary.json")))
assert s["complete"] and [d["status"] for d in s["days"]] == ["done"] * 3, s["days"]
print("equal: %d figures of summary.json and the 3 fit.json" % compared)
PY
"$repo/scripts/slurm-local.sh" stop
"$repo/scripts/slurm-local.sh" status >/dev/null 2>&1 && fail "daemons still up after stop"
t4=$(date +%s)
echo "PASS: slurm start $((t1 - t0)) s, local campaign $((t2 - t1)) s, slurm campaign $((t3 - t2)) s, stop $((t4 - t3)) s"
