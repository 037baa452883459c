#!/usr/bin/env python3
"""Independent Compact RINEX 1.0 (Hatanaka, RINEX 2) -> RINEX 2.11 decoder, written for the
michi table test from Hatanaka's format description (CRX2RNX algorithm: text differences for
epoch lines and flags, arc-order integer differences for values); shares no code with michi.
usage: crx1_decode.py IN.16d > OUT.16o  (after `gzip -dc FILE.16d.Z > IN.16d`)
Checked: its output equals, epoch by epoch, the plain Orekit files badg0440.16o / brmu0440.16o
(obs/2016_044_orekit) on their 599 / 600 common epochs."""
import sys


def repair(old, diff):
    """Text difference of CRX: ' ' keeps the old char, '&' sets a blank, others replace."""
    out = list(old)
    if len(diff) > len(out):
        out += [' '] * (len(diff) - len(out))
    for i, c in enumerate(diff):
        if c == ' ':
            continue
        out[i] = ' ' if c == '&' else c
    return ''.join(out)


class Field:
    def __init__(self):
        self.u = None  # u[0] value, u[k] k-th difference
        self.order = 0
        self.arc = 0

    def feed(self, tok):
        if tok == '':
            self.u = None
            return None
        if '&' in tok:
            k, v = tok.split('&')
            self.arc = int(k)
            self.u = [int(v)] + [0] * self.arc
            self.order = 0
            return self.u[0]
        if self.u is None:
            raise ValueError('difference without initialisation: ' + tok)
        d = int(tok)
        if self.order < self.arc:
            self.order += 1
        m = self.order
        self.u[m] = d
        for i in range(m - 1, -1, -1):
            self.u[i] += self.u[i + 1]
        return self.u[0]


def fmt_value(y):
    s = '-' if y < 0 else ''
    a = abs(y)
    txt = '%s%d.%03d' % (s, a // 1000, a % 1000)
    return '%14s' % txt


def main():
    lines = open(sys.argv[1], encoding='latin-1').read().split('\n')
    if lines and lines[-1] == '':
        lines.pop()
    out = sys.stdout
    i = 2  # skip the two CRINEX lines
    ntypes = 0
    while True:
        l = lines[i]
        i += 1
        out.write(l + '\n')
        if 'TYPES OF OBSERV' in l[60:] and l[:6].strip():
            ntypes = int(l[:6])
        if 'END OF HEADER' in l[60:]:
            break
    epoch = ''
    sats = {}  # prn -> (fields, flags)
    while i < len(lines):
        l = lines[i]
        i += 1
        if l.startswith('&'):
            epoch = ' ' + l[1:]
            sats = {}
        else:
            epoch = repair(epoch, l)
        flag = int(epoch[28:29]) if epoch[28:29].strip() else 0
        n = int(epoch[29:32])
        if flag > 1:
            out.write(epoch[:32].rstrip().ljust(32)[:32].rstrip() + '\n')
            for _ in range(n):
                out.write(lines[i] + '\n')
                i += 1
            continue
        clock = lines[i]
        i += 1
        prns = [epoch[32 + 3 * k:35 + 3 * k] for k in range(n)]
        head = epoch[:32]
        ep_out = head + ''.join(prns[:12])
        for k in range(12, n, 12):
            ep_out += '\n' + ' ' * 32 + ''.join(prns[k:k + 12])
        out.write(ep_out.rstrip() + '\n')
        new = {}
        for p in prns:
            d = lines[i]
            i += 1
            fields, flags = sats.get(p, (None, ''))
            if fields is None:
                fields = [Field() for _ in range(ntypes)]
            parts = d.split(' ', ntypes)
            toks = parts[:ntypes] + [''] * (ntypes - min(ntypes, len(parts)))
            flags = repair(flags, parts[ntypes] if len(parts) > ntypes else '')
            vals = [f.feed(t) for f, t in zip(fields, toks)]
            new[p] = (fields, flags)
            fl = flags.ljust(2 * ntypes)
            rec = ''
            for k, v in enumerate(vals):
                if v is None:
                    rec += ' ' * 16
                else:
                    rec += fmt_value(v) + fl[2 * k] + fl[2 * k + 1]
                if k % 5 == 4 or k == ntypes - 1:
                    out.write(rec.rstrip() + '\n')
                    rec = ''
        sats = new


main()
