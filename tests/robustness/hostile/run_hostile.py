#!/usr/bin/env python3
"""The hostile suite (issue #12): hand-made attacks on `vellum`, each run as a user would run it,
under a time limit and a memory cap, with what must come of it.

Cases live in the cases_*.py modules beside this script, one module per class of attack; each
defines `cases(ctx)` returning a list of Case. Large inputs (decoder bombs, endless streams,
huge documents) are generated here at run time, never committed. Every case runs with both
backends unless it names one.

A case passes when the process
  - ends within TIME_LIMIT_S and peaks under MEMORY_LIMIT_MIB of RSS,
  - exits as expected: "error" = exit 1 with "vellum: error: " on stderr (and the case's
    `error` pattern, e.g. a FILE:LINE:COL position, if it has one), "render" = exit 0 with a
    PNG written, "any" = either of those,
  - never dies by a signal or a sanitizer report,
  - leaves the output untouched on failure (the runner puts a sentinel file there first), and
  - passes the case's own `check(result)` if it has one (e.g. no file contents on stderr).
"""

import argparse
import dataclasses
import importlib.util
import os
import re
import resource
import signal
import subprocess
import sys
import time
from typing import Callable, List, Optional

# Per run: the bound ("within 10 s and 1 GB each"), generous for Release on a loaded
# 2-core machine (the work budget refuses in milliseconds; a render of an accepted case is small).
TIME_LIMIT_S = 10.0
MEMORY_LIMIT_MIB = 1024
# The address space a run may map: past the RSS cap, so an allocation spike fails inside the
# process (bad_alloc, caught or not) instead of paging the machine to death. llvmpipe's JIT
# and threads reserve ~1 GiB of virtual memory on their own, hence the headroom.
ADDRESS_SPACE_LIMIT_BYTES = 4 << 30
# Under AddressSanitizer (--sanitized): ASan maps terabytes of shadow, so no address-space cap;
# its shadow, quarantine and redzones and its slower code get this much more time and memory.
SANITIZED_FACTOR = 4
SENTINEL = b"sentinel: vellum must not touch this file when it fails\n"
HERE = os.path.dirname(os.path.abspath(__file__))


@dataclasses.dataclass
class Case:
    """One attack. `args` follow `vellum` ("render", input, ...); the literal "{out}" stands for
    the output path the runner prepares and "{backend}" for the backend (added as
    `--backend B` when neither appears)."""
    name: str
    args: List[str]
    expect: str = "error"  # "error", "render" or "any"
    error: Optional[str] = None  # a regex the stderr must match when the run fails
    stdin: Optional[bytes] = None  # bytes fed on stdin
    stdin_cmd: Optional[List[str]] = None  # or a program whose output is piped to stdin
    backends: tuple = ("gl", "cairo")
    output_is_file: bool = True  # False: "{out}" is a device/FIFO/link the case set up itself
    check: Optional[Callable[["Result"], Optional[str]]] = None  # returns a failure or None
    time_limit_s: float = TIME_LIMIT_S


@dataclasses.dataclass
class Result:
    case: Case
    backend: str
    rc: int
    stderr: str
    elapsed_s: float
    peak_mib: float
    out: str


class Context:
    """What a cases() function gets: a scratch folder of its own and the vellum binary."""

    def __init__(self, workdir: str, vellum: str, module: str):
        self.dir = os.path.join(workdir, module)
        os.makedirs(self.dir, exist_ok=True)
        self.vellum = vellum

    def path(self, name: str) -> str:
        return os.path.join(self.dir, name)

    def write(self, name: str, data) -> str:
        """Writes `data` (str or bytes) to a file in the scratch folder; returns its path."""
        p = self.path(name)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
        return p


def load_cases(workdir: str, vellum: str, only: Optional[str],
               module_only: Optional[str] = None) -> List[Case]:
    """The cases of every cases_*.py module (or of `module_only`, e.g. "cases_output"), whose
    names match `only`. Loading a module runs its generators and set-up."""
    cases = []
    for name in sorted(os.listdir(HERE)):
        if not (name.startswith("cases_") and name.endswith(".py")):
            continue
        module = name[:-3]
        if module_only is not None and module != module_only:
            continue
        spec = importlib.util.spec_from_file_location(module, os.path.join(HERE, name))
        mod = importlib.util.module_from_spec(spec)
        sys.path.insert(0, HERE)
        spec.loader.exec_module(mod)
        for c in mod.cases(Context(workdir, vellum, module)):
            c.name = f"{module[len('cases_'):]}/{c.name}"
            if only is None or re.search(only, c.name):
                cases.append(c)
    return cases


def limit_child(sanitized: bool):
    if not sanitized:
        resource.setrlimit(resource.RLIMIT_AS,
                           (ADDRESS_SPACE_LIMIT_BYTES, ADDRESS_SPACE_LIMIT_BYTES))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    os.setsid()


def run_case(case: Case, backend: str, vellum: str, workdir: str, env, sanitized: bool) -> Result:
    out = os.path.join(workdir, "out", case.name.replace("/", "_") + f".{backend}.png")
    args = [a.replace("{backend}", backend) for a in case.args]
    if case.output_is_file:
        os.makedirs(os.path.dirname(out), exist_ok=True)
        with open(out, "wb") as f:
            f.write(SENTINEL)
        args = [a.replace("{out}", out) for a in args]
    if args and args[0] == "render" and "--backend" not in args:
        args += ["--backend", backend]
    producer = None
    stdin = subprocess.DEVNULL
    if case.stdin_cmd is not None:
        producer = subprocess.Popen(case.stdin_cmd, stdout=subprocess.PIPE,
                                    stderr=subprocess.DEVNULL)
        stdin = producer.stdout
    elif case.stdin is not None:
        stdin = subprocess.PIPE
    start = time.monotonic()
    proc = subprocess.Popen([vellum] + args, stdin=stdin, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, env=env,
                            preexec_fn=lambda: limit_child(sanitized))
    if producer is not None:
        producer.stdout.close()  # vellum holds the read end; the producer gets SIGPIPE at exit
    stderr = b""
    timed_out = False
    try:
        _, stderr = proc.communicate(input=case.stdin, timeout=case.time_limit_s)
    except subprocess.TimeoutExpired:
        timed_out = True
        os.killpg(proc.pid, signal.SIGKILL)
        _, stderr = proc.communicate()
    except BrokenPipeError:
        _, stderr = proc.communicate()
    elapsed = time.monotonic() - start
    # wait4 through Popen is gone by now; RUSAGE_CHILDREN's maximum is the largest child so far,
    # so the runner measures each case in a fresh child of its own (see main's --one).
    peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    if producer is not None:
        producer.kill()
        producer.wait()
    rc = -9999 if timed_out else proc.returncode
    return Result(case, backend, rc, stderr.decode("utf-8", "replace"), elapsed, peak_kib / 1024,
                  out)


def judge(r: Result, memory_limit_mib: float) -> Optional[str]:
    c = r.case
    tail = r.stderr[-1500:]
    if r.rc == -9999:
        return f"still running after {c.time_limit_s} s"
    if r.rc < 0:
        return f"killed by signal {-r.rc}\n{tail}"
    if r.rc not in (0, 1):
        return f"exit code {r.rc}\n{tail}"
    if r.peak_mib > memory_limit_mib:
        return f"peak RSS {r.peak_mib:.0f} MiB (limit {memory_limit_mib:.0f})"
    if r.elapsed_s > c.time_limit_s:
        return f"took {r.elapsed_s:.1f} s"
    if c.expect == "error" and r.rc != 1:
        return "rendered, but an error was expected"
    if c.expect == "render" and r.rc != 0:
        return f"failed, but a render was expected:\n{tail}"
    if r.rc == 1:
        if "vellum: error: " not in r.stderr:
            return f"exit 1 without 'vellum: error: ': {tail!r}"
        if c.error is not None and not re.search(c.error, r.stderr):
            return f"stderr does not match {c.error!r}: {tail!r}"
        if c.output_is_file:
            with open(r.out, "rb") as f:
                if f.read() != SENTINEL:
                    return "the output file was touched although the run failed"
    if r.rc == 0 and c.output_is_file:
        with open(r.out, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                return "exit 0 but no PNG written"
    if c.check is not None:
        return c.check(r)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vellum", required=True)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--only", help="run the cases whose name matches this regex")
    ap.add_argument("--one", nargs=2, metavar=("CASE", "BACKEND"), help=argparse.SUPPRESS)
    ap.add_argument("--verbose", action="store_true", help="print every case's figures")
    ap.add_argument("--sanitized", action="store_true",
                    help=f"vellum is an ASan build: no address-space cap, {SANITIZED_FACTOR}x "
                    "the time and memory limits")
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    env = dict(os.environ)
    # A sanitizer report must not look like exit code 1 (ASan's default exitcode).
    env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":exitcode=86"
    env["UBSAN_OPTIONS"] = env.get("UBSAN_OPTIONS", "") + ":halt_on_error=1:exitcode=87"

    if args.one:
        # One case in this (fresh) process, so RUSAGE_CHILDREN is that run's own peak, with
        # its module's set-up made afresh (cases set up links, FIFOs and files they then check);
        # only its own module is loaded, so other modules' generators do not run again.
        name, backend = args.one
        module = "cases_" + name.split("/", 1)[0]
        case = next(c for c in load_cases(args.workdir, args.vellum, None, module)
                    if c.name == name)
        factor = SANITIZED_FACTOR if args.sanitized else 1
        case.time_limit_s *= factor
        r = run_case(case, backend, args.vellum, args.workdir, env, args.sanitized)
        failure = judge(r, MEMORY_LIMIT_MIB * factor)
        print(f"{r.rc}\t{r.elapsed_s:.2f}\t{r.peak_mib:.0f}")
        if failure:
            print(failure)
        return 1 if failure else 0

    cases = load_cases(args.workdir, args.vellum, args.only)
    failures = []
    counts = {"error": 0, "render": 0}
    for c in cases:
        for backend in c.backends:
            p = subprocess.run([sys.executable, os.path.abspath(__file__), "--vellum",
                                args.vellum, "--workdir", args.workdir, "--one", c.name, backend]
                               + (["--sanitized"] if args.sanitized else []),
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            lines = p.stdout.splitlines()
            figures = lines[0].split("\t") if lines else ["?", "?", "?"]
            label = f"{c.name} [{backend}]"
            if args.verbose:
                print(f"{label}: exit {figures[0]}, {figures[1]} s, {figures[2]} MiB")
            if p.returncode != 0:
                failures.append(f"{label}: " + "\n".join(lines[1:] or lines))
            else:
                counts["error" if figures[0] == "1" else "render"] += 1
    total = sum(len(c.backends) for c in cases)
    print(f"hostile: {total} runs of {len(cases)} cases: {counts['render']} rendered, "
          f"{counts['error']} refused cleanly, {len(failures)} failures")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
