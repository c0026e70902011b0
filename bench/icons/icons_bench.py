#!/usr/bin/env python3
"""Times real icons through vellum (GL and Cairo) and rsvg-convert in the same run (issue #13).

The subset is fixed by rule, so anyone with the same package versions renders the same files:
for each theme directory (breeze, elementary-xfce, suru under /usr/share/icons), every regular
.svg file (symbolic links skipped), sorted by path, duplicates by content dropped; then every
Nth of them, N = count // PER_THEME, the first PER_THEME taken. The files are copied into
WORKDIR/in as THEME-NNN-NAME.svg (no two share a basename). Each is rendered 256 px wide.

Timed, per round (the order of the renderers alternates between rounds, so a machine that
slows down or speeds up does not favour one):
  process  one `vellum render` per file for --backend gl and cairo, one rsvg-convert per file;
  batch    one `vellum render --list FILE -o DIR/` per backend (all files in one process),
           and with --jobs N when --jobs is given.
The table gives min, median and max seconds over the rounds, wall clock and CPU (user + system
of the child processes, every thread), and the throughput at the median wall time.
After timing, each GL and Cairo render is compared with rsvg-convert's (vellum compare) and the
icons that differ most are named, for looking at.
"""

import argparse
import hashlib
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time

THEMES = ["breeze", "elementary-xfce", "suru"]
WIDTH = 256


def pick_icons(icons_root, per_theme):
    picked = []
    for theme in THEMES:
        root = os.path.join(icons_root, theme)
        files = []
        for dirpath, _dirs, names in os.walk(root):
            for name in names:
                path = os.path.join(dirpath, name)
                if name.endswith(".svg") and not os.path.islink(path) and os.path.isfile(path):
                    files.append(path)
        files.sort()
        seen = set()
        unique = []
        for path in files:
            with open(path, "rb") as f:
                digest = hashlib.sha1(f.read()).hexdigest()
            if digest not in seen:
                seen.add(digest)
                unique.append(path)
        if not unique:
            sys.exit(f"icons_bench: no SVG files under {root}")
        stride = max(1, len(unique) // per_theme)
        chosen = unique[::stride][:per_theme]
        picked += [(theme, i, path) for i, path in enumerate(chosen)]
    return picked


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(fn):
    """Wall seconds, CPU seconds of the child processes (user + system, all their threads),
    and the failure count. CPU time is the steadier figure on a shared machine."""
    cpu = children_cpu()
    start = time.perf_counter()
    failures = fn()
    return time.perf_counter() - start, children_cpu() - cpu, failures


def per_process(cmd_for, inputs, outdir):
    def run():
        failures = 0
        for src in inputs:
            out = os.path.join(outdir, os.path.splitext(os.path.basename(src))[0] + ".png")
            r = subprocess.run(cmd_for(src, out), stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
            failures += r.returncode != 0
        return failures
    return run


def batch(cmd):
    def run():
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        # Exit 1 means some documents failed: count the error lines.
        return sum(1 for line in r.stderr.splitlines() if line.startswith("vellum: error:"))
    return run


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vellum", default="build/bin/vellum")
    ap.add_argument("--rsvg", default="rsvg-convert")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--per-theme", type=int, default=67, help="icons per theme (default 67)")
    ap.add_argument("--jobs", type=int, default=0, help="also time batch mode with --jobs N")
    ap.add_argument("--icons-root", default="/usr/share/icons")
    ap.add_argument("--workdir", default="/tmp/vellum-icons-bench")
    args = ap.parse_args()
    vellum = os.path.abspath(args.vellum)

    shutil.rmtree(args.workdir, ignore_errors=True)
    indir = os.path.join(args.workdir, "in")
    os.makedirs(indir)
    inputs = []
    for theme, i, path in pick_icons(args.icons_root, args.per_theme):
        dst = os.path.join(indir, f"{theme}-{i:03d}-{os.path.basename(path)}")
        shutil.copyfile(path, dst)
        inputs.append(dst)
    listfile = os.path.join(args.workdir, "list.txt")
    with open(listfile, "w") as f:
        f.write("".join(p + "\n" for p in inputs))

    def outdir(name):
        d = os.path.join(args.workdir, "out", name)
        os.makedirs(d, exist_ok=True)
        return d

    def vellum_one(backend):
        return lambda src, out: [vellum, "render", src, "-o", out, "--width", str(WIDTH),
                                 "--backend", backend]

    def vellum_batch(backend, jobs=1):
        d = outdir(f"batch-{backend}-j{jobs}")
        cmd = [vellum, "render", "--list", listfile, "-o", d + "/", "--width", str(WIDTH),
               "--backend", backend, "--quiet"]
        return batch(cmd + (["--jobs", str(jobs)] if jobs > 1 else []))

    rsvg = lambda src, out: [args.rsvg, "-w", str(WIDTH), "-o", out, src]
    cases = [
        ("process", "vellum gl", per_process(vellum_one("gl"), inputs, outdir("gl"))),
        ("process", "vellum cairo", per_process(vellum_one("cairo"), inputs, outdir("cairo"))),
        ("process", "rsvg-convert", per_process(rsvg, inputs, outdir("rsvg"))),
        ("batch", "vellum gl", vellum_batch("gl")),
        ("batch", "vellum cairo", vellum_batch("cairo")),
    ]
    if args.jobs > 1:
        cases += [
            ("batch", f"vellum gl --jobs {args.jobs}", vellum_batch("gl", args.jobs)),
            ("batch", f"vellum cairo --jobs {args.jobs}", vellum_batch("cairo", args.jobs)),
        ]
    times = {(mode, name): [] for mode, name, _ in cases}
    cpu_times = {(mode, name): [] for mode, name, _ in cases}
    failures = {}
    for r in range(args.rounds):
        for mode in ("process", "batch"):
            group = [c for c in cases if c[0] == mode]
            if r % 2 == 1:
                group.reverse()
            for mode_, name, fn in group:
                seconds, cpu, failed = timed(fn)
                times[(mode_, name)].append(seconds)
                cpu_times[(mode_, name)].append(cpu)
                failures[(mode_, name)] = failed
                print(f"round {r + 1}: {mode_:7} {name:26} {seconds:7.2f} s wall "
                      f"{cpu:7.2f} s CPU", file=sys.stderr)

    n = len(inputs)
    print(f"\n{n} icons ({args.per_theme} per theme: {', '.join(THEMES)}), {WIDTH} px wide, "
          f"{args.rounds} rounds, {time.strftime('%Y-%m-%d')}, {os.cpu_count()} CPUs")
    print(f"{'mode':8} {'renderer':26} {'wall s: min':>11} {'median':>7} {'max':>7} "
          f"{'files/s':>8} {'CPU s: min':>11} {'median':>7} {'max':>7} {'failed':>6}")
    for mode, name, _ in cases:
        t = times[(mode, name)]
        c = cpu_times[(mode, name)]
        med = statistics.median(t)
        print(f"{mode:8} {name:26} {min(t):11.2f} {med:7.2f} {max(t):7.2f} {n / med:8.1f} "
              f"{min(c):11.2f} {statistics.median(c):7.2f} {max(c):7.2f} "
              f"{failures[(mode, name)]:6}")

    def med(table, mode, name):
        return statistics.median(table[(mode, name)])
    for label, table in (("wall", times), ("CPU", cpu_times)):
        print(f"\n{label}: per process, GL time / Cairo time: "
              f"{med(table, 'process', 'vellum gl') / med(table, 'process', 'vellum cairo'):.2f}"
              f" (target <= 2)")
        print(f"{label}: batch, GL throughput / Cairo throughput: "
              f"{med(table, 'batch', 'vellum cairo') / med(table, 'batch', 'vellum gl'):.2f}"
              f" (target >= 1.5)")

    # Agreement with rsvg-convert, untimed: the icons where each backend differs most.
    for backend in ("gl", "cairo"):
        scored = []
        for src in inputs:
            stem = os.path.splitext(os.path.basename(src))[0] + ".png"
            a = os.path.join(args.workdir, "out", backend, stem)
            b = os.path.join(args.workdir, "out", "rsvg", stem)
            if not (os.path.exists(a) and os.path.exists(b)):
                continue
            r = subprocess.run([vellum, "compare", a, b, "--json"], capture_output=True,
                               text=True)
            if r.returncode == 0:
                scored.append((json.loads(r.stdout)["percent_over"], stem))
        scored.sort(reverse=True)
        worst = ", ".join(f"{s} {p:.1f}%" for p, s in scored[:5])
        print(f"{backend} vs rsvg-convert: {sum(p > 1.0 for p, _ in scored)} of {len(scored)} "
              f"icons differ on > 1 % of pixels; most: {worst}")
    print(f"outputs under {os.path.join(args.workdir, 'out')}")


if __name__ == "__main__":
    main()
