#!/usr/bin/env bash
# Packs what a device check runs (tools/device/README.md): the four programs, every shared
# library they load, glibc's loader included, the font they read and check.sh, into
# .devpack/vellum-devpack.tar.xz. The device image has no Debian libraries, so the pack carries
# its own; check.sh starts each program through the packed loader, so the image's glibc does not
# matter either.
#
# usage: tools/device/pack.sh [BUILD_DIR]   (default: build; Release, VELLUM_BUILD_BENCH=ON)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(realpath "${1:-$root/build}")
out_dir=$root/.devpack
archive=$out_dir/vellum-devpack.tar.xz
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
# The carry limit of a device call is 64 MiB for the whole working tree; the pack stays far
# below it so the tree itself still fits.
max_archive_bytes=$((32 * 1024 * 1024))

programs=(bin/text_bench bin/render_bench bin/gl_backend_tests bin/vellum)

# Never packed: OSMesa and what it pulls in (LLVM, Z3), ~150 MB the device does not need (it
# has EGL). gl_backend opens libOSMesa at run time (gl_context.cpp), so no program or library in
# the closure may list these: one that does is an error, not a library to leave out.
is_forbidden() {
    case $1 in
        libOSMesa.so* | libLLVM* | libz3.so*) return 0 ;;
        *) return 1 ;;
    esac
}

for p in "${programs[@]}"; do
    if [[ ! -x $build/$p ]]; then
        echo "pack.sh: $build/$p is missing: build with -DVELLUM_BUILD_BENCH=ON first" >&2
        exit 1
    fi
done
[[ -r $font ]] || {
    echo "pack.sh: $font is missing (apt-get install fonts-dejavu-core)" >&2
    exit 1
}

# The closure as this machine's loader resolves it: every "name => path" ldd prints for the
# programs, and the loader itself (ldd lists it by path alone).
declare -A packed=()
libc=""
forbidden=()
missing=()
while read -r name arrow path _; do
    [[ $arrow == "=>" ]] || continue
    if is_forbidden "$name"; then
        [[ " ${forbidden[*]} " == *" $name "* ]] || forbidden+=("$name")
    elif [[ $path != /* ]]; then
        [[ " ${missing[*]} " == *" $name "* ]] || missing+=("$name")
    else
        # libc as dpkg knows it (/lib, not the /usr/lib it links to), for the glibc below.
        if [[ $name == libc.so.6 ]]; then libc=$path; fi
        packed[$name]=$(realpath "$path")
    fi
done < <(for p in "${programs[@]}"; do ldd "$build/$p"; done)
interp=$(readelf -l "$build/${programs[0]}" |
    sed -n 's/.*Requesting program interpreter: \(.*\)]/\1/p')
packed[$(basename "$interp")]=$(realpath "$interp")
# The rest of glibc too (libpthread, libdl, librt... stubs since 2.34): the EGL vendor library
# is the machine's and may need them, and one taken from the machine's own glibc next to this
# libc fails on GLIBC_PRIVATE symbols.
while read -r lib; do
    packed[$(basename "$lib")]=$(realpath "$lib")
done < <(dpkg -L "$(dpkg -S "$libc" | cut -d: -f1,2)" |
    grep -E "^$(dirname "$libc")/lib[^/]*\.so\.[0-9]+$")
if ((${#forbidden[@]} > 0)); then
    echo "pack.sh: the programs load ${forbidden[*]}: gl_backend must dlopen libOSMesa" >&2
    exit 1
fi
if ((${#missing[@]} > 0)); then
    echo "pack.sh: not found on this machine: ${missing[*]}" >&2
    exit 1
fi

stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/bin" "$stage/lib" "$stage/fonts" "$stage/tools/device"
for p in "${programs[@]}"; do cp "$build/$p" "$stage/bin/"; done
# Each library under the name the programs ask for, its symlinks resolved.
for name in "${!packed[@]}"; do cp "${packed[$name]}" "$stage/lib/$name"; done
cp "$font" "$stage/fonts/"
cp "$root/tools/device/check.sh" "$stage/tools/device/"

rm -rf "$out_dir"
mkdir -p "$out_dir"
# -T0: xz on every core. -9 (a 64 MiB window) since the pack travels with every device call.
tar -C "$stage" -cf - bin lib fonts tools | xz -9 -T0 >"$archive"

echo "packed ${#packed[@]} libraries (${#programs[@]} programs) into $archive"
(cd "$stage" && du -sh bin lib fonts | sed 's/^/  unpacked /')
echo "largest libraries:"
(cd "$stage/lib" && du -h -- * | sort -rh | head -5 | sed 's/^/  /')
size=$(stat -c %s "$archive")
echo "archive: $size bytes ($((size / 1024 / 1024)) MiB; limit here $((max_archive_bytes / 1024 / 1024)) MiB)"
if ((size > max_archive_bytes)); then
    echo "pack.sh: the archive is over ${max_archive_bytes} bytes; the largest libraries are above" >&2
    exit 1
fi
