#!/usr/bin/env python3
"""Runs `vellum render` on mutated documents (issue #6): every run must exit 0 (rendered) or 1
(a clear error on stderr, "vellum: error: ..."), never by a signal or a sanitizer report, within
a time limit and a memory limit. The documents come from mutate_docs (the same mutation engine
as the in-process test); every fifth one renders with the GL backend, the rest with Cairo."""

import argparse
import os
import re
import resource
import subprocess
import sys
import time

TIME_LIMIT_S = 20.0  # Per run, generous for ASan+UBSan on a loaded 2-core machine.
# Peak RSS per run. The CLI's own budget is far lower; ASan's shadow and quarantine need the
# headroom (measured ~300 MiB for the largest fixture under ASan).
MEMORY_LIMIT_KIB = 1536 * 1024
# The documents that multiply work through `use` (fixtures/fuzz/work-*.svg) must be refused by
# the work budget (scene/work_budget.h) with exit 1. The refusal itself takes milliseconds;
# this bounds the whole process (start-up, font set-up and parse, 0.45 s in Release under
# load) with room for ASan.
WORK_REFUSAL_LIMIT_S = 5.0
FUZZ_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "fixtures", "fuzz")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--vellum", required=True)
    ap.add_argument("--mutate-docs", required=True)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=6)
    args = ap.parse_args()

    docs = os.path.join(args.workdir, "docs")
    subprocess.run([args.mutate_docs, docs, str(args.count), str(args.seed)], check=True)
    env = dict(os.environ)
    # A sanitizer report must not look like exit code 1 (ASan's default exitcode).
    env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":exitcode=86"
    env["UBSAN_OPTIONS"] = env.get("UBSAN_OPTIONS", "") + ":halt_on_error=1:exitcode=87"
    failures = []
    counts = {0: 0, 1: 0}
    for i, name in enumerate(sorted(os.listdir(docs))):
        path = os.path.join(docs, name)
        backend = "gl" if i % 5 == 0 else "cairo"
        out = os.path.join(args.workdir, "out.png")
        cmd = [args.vellum, "render", path, "-o", out, "--width", "64", "--backend", backend]
        start = time.monotonic()
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
        try:
            _, stderr = proc.communicate(timeout=TIME_LIMIT_S)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            failures.append(f"{path}: {backend}: still running after {TIME_LIMIT_S} s")
            continue
        elapsed = time.monotonic() - start
        rc = proc.returncode
        # RUSAGE_CHILDREN is the largest child so far: a growing maximum still bounds this run.
        peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
        text = stderr.decode("utf-8", "replace")
        if rc < 0:
            failures.append(f"{path}: {backend}: killed by signal {-rc}\n{text[-2000:]}")
        elif rc not in (0, 1):
            failures.append(f"{path}: {backend}: exit code {rc}\n{text[-2000:]}")
        elif rc == 1 and "vellum: error:" not in text:
            failures.append(f"{path}: {backend}: exit 1 without an error message: {text!r}")
        elif peak_kib > MEMORY_LIMIT_KIB:
            failures.append(f"{path}: {backend}: peak RSS {peak_kib // 1024} MiB")
        else:
            counts[rc] += 1
        if elapsed > TIME_LIMIT_S / 2:
            print(f"slow: {path}: {backend}: {elapsed:.1f} s", file=sys.stderr)
    for name in sorted(os.listdir(FUZZ_DIR)):
        if not name.startswith("work-"):
            continue
        path = os.path.join(FUZZ_DIR, name)
        for backend in ("gl", "cairo"):
            out = os.path.join(args.workdir, "out.png")
            start = time.monotonic()
            proc = subprocess.run([args.vellum, "render", path, "-o", out, "--backend", backend],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env,
                                  timeout=TIME_LIMIT_S)
            elapsed = time.monotonic() - start
            text = proc.stderr.decode("utf-8", "replace")
            # FILE:LINE:COL: every work-* fixture's first item past the limit is an element's.
            expected = rf"vellum: error: {re.escape(path)}:\d+:\d+: the scene needs"
            if proc.returncode != 1 or not re.search(expected, text):
                failures.append(f"{path}: {backend}: not refused by the work budget "
                                f"(exit {proc.returncode}): {text[-500:]!r}")
            elif elapsed > WORK_REFUSAL_LIMIT_S:
                failures.append(f"{path}: {backend}: refused after {elapsed:.1f} s")
    print(f"cli_mutation: {counts[0]} rendered, {counts[1]} refused with an error, "
          f"{len(failures)} failures", file=sys.stderr)
    for f in failures:
        print(f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
