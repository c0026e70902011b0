#!/usr/bin/env python3
"""Stress the process teardown of the GL test binaries and the CLI (issue #12, "a crash at exit").

Runs each GoogleTest case of the GL test binaries alone (`--gtest_filter=Suite.Name`, as ctest
does) and `vellum render` on the fixtures with each backend and GL context, many times over,
several at once, so exits overlap with other processes' start-up and llvmpipe's threads compete
for the cores. Every run that dies by a signal, reports a sanitizer error or fails is counted by
cause; a crash leaves a core in the run's own folder (RLIMIT_CORE raised for the child; the
kernel's core_pattern must be a plain file name such as the default "core"), and the script
keeps `gdb -batch` backtraces of all threads from it under --keep.

  nice -n 19 tools/stress_exit.py --build build --runs 2000 --jobs 4
  nice -n 19 tools/stress_exit.py --build build-asan --runs 300 --jobs 3   # an ASan build

By default glibc's allocator is told to overwrite memory as it is freed and to keep no
per-thread cache of freed blocks (GLIBC_TUNABLES glibc.malloc.perturb and tcache_count=0): a
read of memory freed by an earlier exit handler then finds garbage at once, so a use after free
during teardown crashes every run instead of once in thousands (the exit crash of issue #12
went from 1 in >200 runs to 3 in 3); under ASan, its allocator fills freed blocks the same way.
--no-poison runs with the allocator as it is.

Exit status: 0 when every run passed, 1 otherwise. The summary line reads
  "stress_exit: N runs, F failures (signal SIGSEGV: k, ...)".
"""

import argparse
import collections
import concurrent.futures
import glob
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
# The GL binaries: each keeps renderers for the life of the process, so each exercises the
# teardown of OSMesa (and EGL in gl_backend_tests) after its tests.
DEFAULT_BINARIES = "gl_*_tests"
SANITIZER_MARK = re.compile(r"ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer)"
                            r"|runtime error: ")


def list_gtests(binary):
    out = subprocess.run([binary, "--gtest_list_tests"], stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, text=True, check=True).stdout
    names, suite = [], None
    for line in out.splitlines():
        if not line.strip():
            continue
        if not line.startswith(" "):
            suite = line.split()[0]
        else:
            names.append(suite + line.split()[0])
    return names


def cli_jobs(vellum):
    """`vellum render` of every fixture that renders, with each backend and GL context."""
    jobs = []
    for svg in sorted(glob.glob(os.path.join(ROOT, "fixtures", "svg", "*.svg"))):
        if "malformed" in os.path.basename(svg):
            continue
        for extra in (["--backend", "gl", "--gl-context", "osmesa"],
                      ["--backend", "gl", "--gl-context", "egl"], ["--backend", "cairo"]):
            label = f"vellum {os.path.basename(svg)} {' '.join(extra[1::2])}"
            jobs.append((label, [vellum, "render", svg, "-o", "out.png", "--width", "64"] + extra))
    return jobs


def raise_core_limit():
    resource.setrlimit(resource.RLIMIT_CORE, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))


def backtrace(binary, core):
    p = subprocess.run(["gdb", "-batch", "-nx", "-ex", "thread apply all bt", binary, core],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return p.stdout


def run_one(job, timeout_s, keep, env):
    label, argv = job
    work = tempfile.mkdtemp(prefix="stress-exit-")
    try:
        try:
            p = subprocess.run(argv, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               env=env, timeout=timeout_s, preexec_fn=raise_core_limit)
            rc, output = p.returncode, p.stdout.decode("utf-8", "replace")
        except subprocess.TimeoutExpired as e:
            rc, output = None, (e.stdout or b"").decode("utf-8", "replace")
        if rc is None:
            cause = "timeout"
        elif rc < 0:
            cause = "signal " + signal.Signals(-rc).name
        elif SANITIZER_MARK.search(output):
            cause = "sanitizer"
        elif rc != 0:
            cause = f"exit {rc}"
        else:
            return label, None, None
        report = None
        if keep:
            os.makedirs(keep, exist_ok=True)
            stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", label)[:120] + f".{os.getpid()}.{time.time_ns()}"
            report = os.path.join(keep, stem + ".txt")
            cores = [c for c in os.listdir(work) if c.startswith("core")]
            with open(report, "w") as f:
                f.write(f"$ {' '.join(argv)}\n{cause}\n--- output (last 8000 chars)\n")
                f.write(output[-8000:])
                for c in cores:
                    f.write(f"\n--- gdb backtrace of {c}\n")
                    f.write(backtrace(argv[0], os.path.join(work, c)))
        return label, cause, report
    finally:
        shutil.rmtree(work, ignore_errors=True)


def burn(seconds):
    """A busy child at the lowest priority: extra load that steals the cores at random moments."""
    return subprocess.Popen([sys.executable, "-c",
                             f"import os,time\nos.nice(19)\nt=time.time()+{seconds}\n"
                             "while time.time()<t: pass"])


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"),
                    help="the build folder whose bin/ holds the binaries (an ASan build works)")
    ap.add_argument("--binaries", default=DEFAULT_BINARIES,
                    help=f"glob of test binaries in bin/ (default {DEFAULT_BINARIES})")
    ap.add_argument("--filter", help="only the jobs whose label matches this regex")
    ap.add_argument("--no-cli", action="store_true", help="leave out the vellum CLI runs")
    ap.add_argument("--runs", type=int, default=1000, help="runs in all (default 1000)")
    ap.add_argument("--jobs", type=int, default=2 * (os.cpu_count() or 2),
                    help="runs at once (default twice the cores)")
    ap.add_argument("--load", type=int, default=0,
                    help="extra busy processes for the whole batch (default 0)")
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per run (default 120)")
    ap.add_argument("--keep", default=os.path.join(tempfile.gettempdir(), "stress-exit-reports"),
                    help="folder for the output and backtraces of failed runs")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-poison", action="store_true",
                    help="leave glibc's allocator as it is (see above)")
    args = ap.parse_args()

    bindir = os.path.join(os.path.abspath(args.build), "bin")
    jobs = []
    for binary in sorted(glob.glob(os.path.join(bindir, args.binaries))):
        for name in list_gtests(binary):
            jobs.append((f"{os.path.basename(binary)} {name}",
                         [binary, f"--gtest_filter={name}"]))
    vellum = os.path.join(bindir, "vellum")
    if not args.no_cli and os.path.exists(vellum):
        jobs += cli_jobs(vellum)
    if args.filter:
        jobs = [j for j in jobs if re.search(args.filter, j[0])]
    if not jobs:
        print("stress_exit: no jobs", file=sys.stderr)
        return 2
    # Every job equally often, in a shuffled order, so neighbours differ from batch to batch.
    rng = random.Random(args.seed)
    order = [jobs[i % len(jobs)] for i in range(args.runs)]
    rng.shuffle(order)

    env = dict(os.environ)
    env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":abort_on_error=1:disable_coredump=0"
    env["UBSAN_OPTIONS"] = env.get("UBSAN_OPTIONS", "") + ":print_stacktrace=1"
    if not args.no_poison:
        tunables = "glibc.malloc.perturb=165:glibc.malloc.tcache_count=0"
        env["GLIBC_TUNABLES"] = ":".join(t for t in (env.get("GLIBC_TUNABLES"), tunables) if t)
        # ASan's allocator ignores those, and cannot see reads from uninstrumented libraries
        # (libOSMesa): it fills freed blocks itself with these.
        env["ASAN_OPTIONS"] += ":max_free_fill_size=4096:free_fill_byte=165"
    burners = [burn(24 * 3600) for _ in range(args.load)]
    causes = collections.Counter()
    by_job = collections.Counter()
    reports = []
    start = time.monotonic()
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = [pool.submit(run_one, j, args.timeout, args.keep, env) for j in order]
            for done, f in enumerate(concurrent.futures.as_completed(futures), 1):
                label, cause, report = f.result()
                if cause is not None:
                    causes[cause] += 1
                    by_job[label] += 1
                    reports.append(report)
                    print(f"FAIL {label}: {cause}" + (f" ({report})" if report else ""),
                          flush=True)
                if done % 200 == 0:
                    print(f"... {done} runs, {sum(causes.values())} failures, "
                          f"{time.monotonic() - start:.0f} s", flush=True)
    finally:
        for b in burners:
            b.kill()
            b.wait()
    failures = sum(causes.values())
    detail = ", ".join(f"{c}: {n}" for c, n in causes.most_common())
    mode = "allocator as is" if args.no_poison else "freed memory poisoned"
    print(f"stress_exit: {args.runs} runs of {len(jobs)} jobs in {time.monotonic() - start:.0f} s"
          f" ({mode}), {failures} failures" + (f" ({detail})" if detail else ""))
    for label, n in by_job.most_common(10):
        print(f"  {n}× {label}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
