# usage: awk -f rinex2_counts.awk FILE.16o  ->  epochs satellite-records values events
# RINEX 2.11 body counts: epochs (flag 0/1), satellite records, non-blank observations, events
# (flag 2-5 records; their n lines skipped).
/TYPES OF OBSERV/ && !h { if (substr($0,1,6) ~ /[0-9]/) nt = substr($0,1,6) + 0 }
/END OF HEADER/ { h = 1; next }
!h { next }
{
  if (skip > 0) { skip--; next }
  if (satlines > 0) {
    for (j = 0; j < 5 && fld < nt; j++) { if (substr($0, 16*j+1, 15) ~ /[^ ]/) vals++; fld++ }
    satlines--; if (fld >= nt) { fld = 0 }
    if (satlines == 0 && pending > 0) { pending--; satlines = per; fld = 0; recs++ }
    next
  }
  if (cont > 0) { cont--; if (cont == 0 && n > 0) { pending = n - 1; satlines = per; fld = 0; recs++ } ; next }
  flag = substr($0, 29, 1) + 0; n = substr($0, 30, 3) + 0
  if (flag >= 2) { events++; skip = n; next }
  ep++; per = int((nt + 4) / 5)
  cont = int((n - 1) / 12)
  if (cont == 0 && n > 0) { pending = n - 1; satlines = per; fld = 0; recs++ }
}
END { printf "%d %d %d %d\n", ep, recs, vals, events }
