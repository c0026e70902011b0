#!/usr/bin/env python3
"""Scores vellum on a resvg conformance set with the shared compare.py and enforces a minimum.

Runs compare.py exactly as ../shared/conformance/README.md shows (width from the reference,
the suite's fonts), reads its --tsv, counts matches by the README's pass rule (fuzz10_pct <= 0.5
and mae <= 1.0) and exits 0 when matches >= --min-matches, 1 otherwise, and SKIP_CODE (77) when
the shared folder is absent, as in a user's clone.
"""
import argparse
import os
import shlex
import subprocess
import sys

SKIP_CODE = 77


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument('--shared', required=True, help='the shared/ folder')
    p.add_argument('--vellum', required=True, help='the vellum executable')
    p.add_argument('--backend', default='cairo', choices=['cairo', 'gl'])
    p.add_argument('--set', default='geom',
                   help="a set name under conformance/sets/, or 'in-scope' for every test the "
                        "manifest marks in_scope=yes")
    p.add_argument('--set-minimum', action='append', default=[], metavar='SET=N',
                   help='also require N matches among the ids of sets/SET.txt (repeatable)')
    p.add_argument('--min-matches', type=int, required=True)
    p.add_argument('--workdir', required=True, help='where renders, the TSV and diffs go')
    p.add_argument('--jobs', type=int, default=2)
    args = p.parse_args()

    conformance = os.path.join(args.shared, 'conformance')
    compare = os.path.join(conformance, 'compare.py')
    # 'in-scope' lets compare.py take the manifest's in_scope=yes rows itself (--scope in).
    whole = args.set == 'in-scope'
    ids = (os.path.join(conformance, 'resvg', 'manifest.tsv') if whole else
           os.path.join(conformance, 'sets', args.set + '.txt'))
    if not (os.path.isfile(compare) and os.path.isfile(ids)):
        print('SKIP: %s not found (no shared conformance corpus here)' % compare)
        return SKIP_CODE

    fonts = os.path.join(conformance, 'resvg', 'fonts')
    render = ' '.join([
        shlex.quote(args.vellum), 'render {svg} -o {out} --width {width}',
        '--backend', args.backend, '--skip-system-fonts', '--font-dir', shlex.quote(fonts),
        '--font-family', shlex.quote('Noto Serif'), '--serif-family', shlex.quote('Noto Serif'),
        '--sans-serif-family', shlex.quote('Noto Sans'), '--cursive-family', 'Yellowtail',
        '--fantasy-family', shlex.quote('Sedgwick Ave Display'),
        '--monospace-family', shlex.quote('Noto Mono'),
        # The corpus's images live in resources/, beside the tests' folders.
        '--resources-dir', shlex.quote(os.path.join(conformance, 'resvg', 'resources'))])
    os.makedirs(args.workdir, exist_ok=True)
    tsv = os.path.join(args.workdir, 'results.tsv')
    diffdir = os.path.join(args.workdir, 'diff')
    selection = ['--scope', 'in'] if whole else ['--ids', ids]
    cmd = [sys.executable, compare, '--jobs', str(args.jobs)] + selection + ['--tsv', tsv,
           '--outdir', os.path.join(args.workdir, 'out'), '--diffdir', diffdir,
           '--render', render]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    sys.stderr.write(proc.stderr)
    if proc.returncode != 0 or not os.path.isfile(tsv):
        print('compare.py failed with exit code %d' % proc.returncode)
        return 1

    matches, total, failing, matched_ids = 0, 0, [], set()
    with open(tsv) as f:
        cols = f.readline().rstrip('\n').split('\t')
        for line in f:
            row = dict(zip(cols, line.rstrip('\n').split('\t')))
            total += 1
            try:
                ok = float(row['fuzz10_pct']) <= 0.5 and float(row['mae']) <= 1.0
            except (KeyError, ValueError):
                ok = False  # No output or a failed comparison.
            if ok:
                matches += 1
                matched_ids.add(row.get('id'))
            else:
                failing.append('%s (fuzz10_pct=%s mae=%s %s)' % (
                    row.get('id'), row.get('fuzz10_pct'), row.get('mae'), row.get('error', '')))
    print('conformance %s/%s: %d of %d match (minimum %d); diffs in %s' % (
        args.set, args.backend, matches, total, args.min_matches, diffdir))
    for f in failing:
        print('  not matching: ' + f)
    passed = matches >= args.min_matches
    for spec in args.set_minimum:
        name, _, minimum = spec.partition('=')
        with open(os.path.join(conformance, 'sets', name + '.txt')) as f:
            members = [l.strip() for l in f if l.strip() and not l.startswith('#')]
        got = sum(1 for i in members if i in matched_ids)
        print('  set %s: %d of %d match (minimum %s)' % (name, got, len(members), minimum))
        passed = passed and got >= int(minimum)
    return 0 if passed else 1


if __name__ == '__main__':
    sys.exit(main())
