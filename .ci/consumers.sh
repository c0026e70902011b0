#!/usr/bin/env bash
# Vellum as a library (issue #14), proved from outside the tree: install the build given as $1
# into a temporary prefix, then build and run three consumers there — CMake's find_package,
# a one-file program through pkg-config, and a FetchContent subproject built as shared
# libraries without the SVG reader — and the Debian package: cpack -G DEB, installed with dpkg (CI's fresh machine)
# or unpacked into a fresh folder (elsewhere), then the pkg-config consumer against it. Each
# consumer renders with Cairo and GL and fails when the two disagree.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
jobs=$(nproc)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "-- install into $tmp/prefix"
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
test -f "$tmp/prefix/include/vellum/scene/canvas.h"
test -f "$tmp/prefix/include/vellum/version.h"
test -x "$tmp/prefix/bin/vellum"
test -f "$tmp/prefix/share/man/man1/vellum.1"
"$tmp/prefix/bin/vellum" --version

echo "-- find_package consumer"
cmake -S examples/consumer -B "$tmp/find" -DCMAKE_PREFIX_PATH="$tmp/prefix" > /dev/null
cmake --build "$tmp/find" -j"$jobs" > /dev/null
"$tmp/find/vellum_consumer" "$tmp"

echo "-- pkg-config consumer (static libraries: --static)"
pc() { PKG_CONFIG_PATH="$1" pkg-config "${@:2}" vellum; }
# shellcheck disable=SC2046
g++ -o "$tmp/pc" examples/consumer/consumer.cpp -DVELLUM_CONSUMER_WITH_GL \
    $(pc "$tmp/prefix/lib/pkgconfig" --static --cflags --libs)
"$tmp/pc" "$tmp"

echo "-- FetchContent consumer (Vellum as a subproject: shared libraries, no SVG reader)"
cmake -S examples/consumer_fetchcontent -B "$tmp/fetch" -DVELLUM_SOURCE_DIR="$PWD" \
    -DBUILD_SHARED_LIBS=ON -DVELLUM_WITH_SVG=OFF -DCMAKE_BUILD_TYPE=Release > /dev/null
# Nothing of Vellum's own leaks into the parent's cache but its options.
if grep -q '^CMAKE_BUILD_TYPE:STRING=RelWithDebInfo' "$tmp/fetch/CMakeCache.txt"; then
    echo "Vellum forced CMAKE_BUILD_TYPE into the parent's cache" >&2
    exit 1
fi
if grep -q 'gtest\|benchmark' "$tmp/fetch/Makefile"; then
    echo "tests or benchmarks were configured in a subproject build" >&2
    exit 1
fi
cmake --build "$tmp/fetch" -j"$jobs" --target vellum_consumer > /dev/null
"$tmp/fetch/vellum_consumer" "$tmp"
readelf -d "$tmp/fetch/_deps/vellum-build/scene/libvellum_scene.so" | grep -q 'SONAME.*libvellum_scene.so.0.2'

echo "-- optional parts: a Cairo-only configuration needs neither OSMesa, EGL nor libxml2"
cmake -S . -B "$tmp/cairo-only" -DVELLUM_WITH_GL=OFF -DVELLUM_WITH_SVG=OFF \
    -DVELLUM_BUILD_BENCH=OFF > "$tmp/cairo-only.log"
if grep -qE '^(pkgcfg_lib_)?(OSMESA|EGL|LIBXML2)' "$tmp/cairo-only/CMakeCache.txt"; then
    echo "a Cairo-only configuration looked for OSMesa, EGL or libxml2" >&2
    exit 1
fi

echo "-- Debian package"
(cd "$build" && cpack -G DEB > "$tmp/cpack.log")
deb=$(ls "$build"/vellum_*.deb)
dpkg-deb --info "$deb" | grep -E 'Package|Version|Depends'
if [ "${CI:-}" = "true" ]; then
    dpkg -i "$deb"
    pkg_path=/usr/lib/pkgconfig
else
    dpkg-deb -x "$deb" "$tmp/deb"
    pkg_path=$tmp/deb/usr/lib/pkgconfig
fi
# shellcheck disable=SC2046
g++ -o "$tmp/deb-consumer" examples/consumer/consumer.cpp -DVELLUM_CONSUMER_WITH_GL \
    $(pc "$pkg_path" --static --cflags --libs)
"$tmp/deb-consumer" "$tmp"
echo "-- consumers passed"
