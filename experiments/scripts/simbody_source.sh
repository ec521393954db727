#!/usr/bin/env bash
# Simbody 3.7 built from Debian's own source package, with NDEBUG (CMake's Release),
# once per machine, into a prefix outside the clone that every clone, `make clean` and
# CI on this machine reuse. Debian builds the same source without a build type, so its
# library keeps every assertion and checked cast: this one runs the model 1.8 times as
# fast with byte-identical trajectories (docs/regression.md, "Which Simbody").
#
#   simbody_source.sh --prefix    print the prefix (complete or not) and exit
#   simbody_source.sh             build it unless complete; print the prefix last
#
# Only what the project links is built: SimTKcommon, SimTKmath, SimTKsimbody (no tests,
# examples, visualizer or documentation). The source comes through the machine's own
# Debian registry, read by a private apt configuration (its own source list and list
# directory, derived from the system's `deb` entries): the system's sources are never
# edited. A complete prefix holds horse-simbody.txt, the marker CMakeLists.txt reads to
# know the library was built with NDEBUG; it is written last, so a build cut short is
# redone. Exit status: 0 complete, 1 the build failed (the log says why).
#
# HORSE_CACHE (default ${XDG_CACHE_HOME:-~/.cache}/horse) is where it all goes.
set -euo pipefail

package=libsimbody-dev
cache=${HORSE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/horse}

die() { echo "simbody: $*" >&2; exit 1; }

version=$(dpkg-query -W -f='${source:Version}' "$package" 2>/dev/null) ||
    die "$package is not installed (make deps installs it); its version names the source to build"
# The prefix is named by the source version and the compiler that builds it.
compiler=gcc
c++ --version 2>/dev/null | head -n1 | grep -qi clang && compiler=clang
compiler="$compiler-$(c++ -dumpfullversion 2>/dev/null || c++ -dumpversion)"
prefix="$cache/simbody-$version-$compiler"
marker="$prefix/horse-simbody.txt"

if [ "${1:-}" = --prefix ]; then
    echo "$prefix"
    exit 0
elif [ $# -gt 0 ]; then
    die "unknown option '$1' (options: --prefix)"
fi

mkdir -p "$cache"
# One build at a time per prefix (two clones running make deps at once).
exec 9>"$prefix.lock"
flock 9
if [ -f "$marker" ]; then
    echo "$prefix"
    exit 0
fi

log="$prefix.log"
work="$cache/simbody-$version-build"
rm -rf "$prefix" "$work"
mkdir -p "$work/apt/lists/partial"
start=$SECONDS
echo "simbody: building Simbody $version from Debian's source with NDEBUG into $prefix" >&2
echo "simbody: about 5 minutes on 2 cores, once per machine (log: $log)" >&2

# deb-src twins of the system's own deb entries (one-line and deb822 files alike).
srclist="$work/apt/sources.list.d"
mkdir -p "$srclist"
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' "$f"
done > "$srclist/src.list"
for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    sed 's/^Types:.*\bdeb\b.*/Types: deb-src/' "$f" > "$srclist/$(basename "$f")"
done
apt_opts=(-o "Dir::Etc::SourceList=$srclist/src.list" -o "Dir::Etc::SourceParts=$srclist"
          -o "Dir::State::Lists=$work/apt/lists" -o "Debug::NoLocking=1")

build() {
    set -x
    apt-get "${apt_opts[@]}" update
    cd "$work"
    apt-get "${apt_opts[@]}" source --download-only "simbody=$version"
    # dpkg-source applies Debian's patches (debian/patches/series).
    dpkg-source --no-check -x ./*.dsc src
    # Debian's patch 0001 requires the visualizer's install directory even with the
    # visualizer off.
    cmake -S src -B obj -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
        -DBUILD_TESTING=OFF -DBUILD_EXAMPLES=OFF -DBUILD_VISUALIZER=OFF \
        -DBUILD_STATIC_LIBRARIES=OFF -DINSTALL_DOCS=OFF \
        -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec"
    cmake --build obj -j"$(nproc)" --target SimTKcommon SimTKmath SimTKsimbody
    cmake --install obj
}
if ! (build) > "$log" 2>&1; then
    rm -rf "$prefix"
    die "the source build failed after $((SECONDS - start)) s (last lines of $log:)
$(tail -n 5 "$log")"
fi
[ -f "$prefix/lib/cmake/simbody/SimbodyConfig.cmake" ] ||
    die "the build finished but installed no lib/cmake/simbody/SimbodyConfig.cmake ($log)"
rm -rf "$work"
cat > "$marker" <<EOF
# Written by experiments/scripts/simbody_source.sh; read by CMakeLists.txt.
source=Debian source $version
build_type=Release
ndebug=ON
compiler=$compiler
built=$(date -u '+%Y-%m-%d %H:%M:%S UTC') in $((SECONDS - start)) s
EOF
echo "simbody: built in $((SECONDS - start)) s" >&2
echo "$prefix"
