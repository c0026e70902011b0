#!/usr/bin/env bash
# The device check (tools/device/README.md): unpacks .devpack/vellum-devpack.tar.xz (made by
# tools/device/pack.sh) into /tmp and runs, each through the packed glibc loader and under a
# timeout, nvidia-smi, gl_backend_tests' EGL cases, text_bench's issue #5 frame comparison,
# render_bench and one `vellum render` through EGL. Run from the repository root, on the device
# (`run` with carry [".devpack"]) or here, where EGL is Mesa's surfaceless llvmpipe.
#
# usage: bash tools/device/check.sh [ARCHIVE]   (default: .devpack/vellum-devpack.tar.xz)
# Logs go to $OUT when set, else ./devcheck-out: check.log (this script's output), one .log per
# program, text_bench.json, render_bench.json and shapes.png: eight files, the most a device
# call returns.
# No -e: a program that fails or times out must not stop the checks after it.
set -uo pipefail

archive=${1:-.devpack/vellum-devpack.tar.xz}
out=${OUT:-$PWD/devcheck-out}
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
nvidia_vendor=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json

mkdir -p "$out"
exec > >(tee "$out/check.log") 2>&1
# tee runs on after the script: closing its input and waiting lets it write check.log's end
# before the device call collects $OUT.
tee_pid=$!
trap 'exec >&- 2>&-; wait "$tee_pid"' EXIT

if [[ ! -r $archive ]]; then
    echo "check.sh: no $archive: run tools/device/pack.sh first (and carry .devpack)"
    exit 1
fi
pack=$(mktemp -d /tmp/vellum-devpack.XXXXXX)
# tar -J needs the xz program, which a bare image may lack; Python's lzma module reads it too.
if command -v xz >/dev/null; then
    tar -xJf "$archive" -C "$pack" || exit 1
else
    python3 -c 'import sys, tarfile; tarfile.open(sys.argv[1]).extractall(sys.argv[2])' \
        "$archive" "$pack" || exit 1
fi
echo "unpacked $archive into $pack"

# The programs read the font from this fixed path; the device image has none (root there), and
# a machine that has one keeps its own.
if [[ -e $font ]]; then
    echo "font: $font already there"
elif mkdir -p "$(dirname "$font")" && cp "$pack/fonts/DejaVuSans.ttf" "$font"; then
    echo "font: installed $font"
else
    echo "font: cannot install $font (not root?): text cases will skip"
fi

# The packed lib/ first, so every library the pack holds wins over the image's; glvnd's vendor
# library (NVIDIA's on the device) is not packed and is found after it: by the packed loader's
# own search (ld.so.cache, /usr/lib) or in the driver's folder, added here.
library_path=$pack/lib
if [[ -e $nvidia_vendor ]]; then
    export __EGL_VENDOR_LIBRARY_FILENAMES=$nvidia_vendor
    echo "EGL vendor: $nvidia_vendor"
    cat "$nvidia_vendor"
    for dir in /usr/local/nvidia/lib64 /usr/local/nvidia/lib; do
        [[ -e $dir/libEGL_nvidia.so.0 ]] && library_path+=:$dir
    done
    ldconfig -p 2>/dev/null | grep -E 'libEGL_nvidia|libnvidia-eglcore'
else
    echo "EGL vendor: the system's (${__EGL_VENDOR_LIBRARY_FILENAMES:-from /usr/share/glvnd/egl_vendor.d})"
fi
echo "library path: $library_path"

# Runs the packed program $2 (arguments after it) under `timeout $1`, its output in
# $out/<program>.log, then prints its exit status and the GL line it printed, if any.
run_packed() {
    local limit=$1 program=$2 log
    shift 2
    log=$out/$program.log
    echo
    echo "== $program $* (timeout ${limit}s)"
    local start=$SECONDS
    timeout -k 5 "$limit" "$pack/lib/ld-linux-x86-64.so.2" --library-path "$library_path" \
        "$pack/bin/$program" "$@" >"$log" 2>&1
    local rc=$?
    local note=""
    ((rc == 124 || rc == 137)) && note=" (timed out)"
    echo "exit $rc after $((SECONDS - start)) s$note"
    grep -E '^(vellum: )?GL: |not found|error while loading' "$log" | sort -u
    return 0
}

echo
echo "== nvidia-smi -L"
if command -v nvidia-smi >/dev/null; then
    timeout 20 nvidia-smi -L
else
    echo "no nvidia-smi here"
fi

# Where each program's libraries come from: any line here, a library the machine lends or a
# "not found", means the pack is not self-contained (the EGL vendor is opened later, not here).
echo
echo "== libraries from outside the pack"
for program in "$pack"/bin/*; do
    "$pack/lib/ld-linux-x86-64.so.2" --library-path "$library_path" --list "$program" |
        grep ' => ' | grep -v " => $pack/lib/" | sed "s|^|$(basename "$program"): |"
done

# The limits add up to 420 s (and 5 s of grace each), so the script ends inside 8 minutes.
# The EGL half of gl_backend_tests takes under a second here.
run_packed 90 gl_backend_tests --gtest_filter='*Egl*'
# The counts, the first failures by name, and why EGL cases skipped, if they did.
grep -E '^\[ +(PASSED|SKIPPED|FAILED) +\] [0-9]+ tests?[.,]' "$out/gl_backend_tests.log"
grep -E '^\[  FAILED  \] [^0-9]' "$out/gl_backend_tests.log" | sed 's/ (.*//' | sort -u | head -20
grep -m1 -E 'no EGL display' "$out/gl_backend_tests.log"

# The issue #5 numbers: BM_Text20k_Ratio's `ratio` (>= 2 wanted), the floor, the planner and
# each text mode's frame. Ratio and Floor fix their own 2 s minimum; all of it took 43 s here.
VELLUM_BENCH_GL=egl run_packed 170 text_bench \
    --benchmark_filter='Text20k_Ratio|Text20k_Floor|Text20k_Plan|Text20k/mode' \
    --benchmark_out="$out/text_bench.json" --benchmark_out_format=json
grep -E '^BM_' "$out/text_bench.log"

# 61 s here on llvmpipe.
VELLUM_BENCH_GL=egl run_packed 110 render_bench --benchmark_min_time=0.2 \
    --benchmark_out="$out/render_bench.json" --benchmark_out_format=json
grep -E '/(gl_analytic|gl_msaa|cairo) ' "$out/render_bench.log"

run_packed 30 vellum render examples/shapes.svg -o "$out/shapes.png" --gl-context egl --verbose
ls -l "$out/shapes.png" 2>/dev/null

rm -rf "$pack"
echo
echo "done in $SECONDS s; logs in $out"
