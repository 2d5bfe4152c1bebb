#!/usr/bin/env bash
# Obtain and build LAMMPS 4 Feb 2025 with PLUGIN, GRANULAR, MPI and shared libraries,
# cached outside the repository, keyed by version and options.  A second call is a no-op.
#
#   tools/lammps.sh            -> prints two lines: LAMMPS_SOURCE_DIR=... and LAMMPS_ROOT=...
#
# Environment:
#   COHESIVE_DISK_CACHE   cache folder (default ~/.cache/cohesive-disk)
#   LAMMPS_SOURCE_DIR     use this LAMMPS source tree instead of fetching one ...
#   LAMMPS_ROOT           ... together with this build/install folder (holds bin/lmp or lmp);
#                         when both are given nothing is fetched or built.
set -euo pipefail

LAMMPS_VERSION=20250204
DEB_VERSION=20250204+dfsg.1-2
ORIG_TARBALL=lammps_20250204+dfsg.1.orig.tar.xz
ORIG_SHA256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
CMAKE_OPTIONS=(-D PKG_PLUGIN=on -D PKG_GRANULAR=on -D BUILD_MPI=on -D BUILD_SHARED_LIBS=on
  -D BUILD_OMP=off -D LAMMPS_EXCEPTIONS=on -D CMAKE_BUILD_TYPE=Release
  -D FFT=FFTW3 -D WITH_JPEG=no -D WITH_PNG=no -D WITH_FFMPEG=no -D WITH_GZIP=yes)

log() { printf '[lammps.sh] %s\n' "$*" >&2; }

if [[ -n "${LAMMPS_SOURCE_DIR:-}" && -n "${LAMMPS_ROOT:-}" ]]; then
  [[ -f "$LAMMPS_SOURCE_DIR/src/lammps.h" ]] || { log "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR has no src/lammps.h"; exit 1; }
  echo "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR"
  echo "LAMMPS_ROOT=$LAMMPS_ROOT"
  exit 0
fi

cache=${COHESIVE_DISK_CACHE:-$HOME/.cache/cohesive-disk}
key=$(printf '%s ' "$LAMMPS_VERSION" "${CMAKE_OPTIONS[@]}" | sha256sum | cut -c1-12)
src_parent="$cache/src"
src="$src_parent/lammps-4Feb2025"
build="$cache/lammps-$LAMMPS_VERSION-$key"
mkdir -p "$cache" "$src_parent"

fetch_source() {
  local dl="$cache/download"
  mkdir -p "$dl"
  if [[ ! -f "$dl/$ORIG_TARBALL" ]] || ! echo "$ORIG_SHA256  $dl/$ORIG_TARBALL" | sha256sum -c --status; then
    log "fetching $ORIG_TARBALL from Debian's archive (trixie deb-src, private apt state)"
    local apt="$cache/apt"
    mkdir -p "$apt/sources" "$apt/lists/partial"
    cat >"$apt/sources/trixie-src.sources" <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    local opts=(-o "Dir::Etc::SourceParts=$apt/sources" -o Dir::Etc::SourceList=/dev/null
      -o "Dir::State::Lists=$apt/lists")
    apt-get "${opts[@]}" update >&2 || log "apt-get update reported an error (continuing)"
    # The .dsc may 404 while the .orig tarball arrives: trust the checksum, not apt's exit code.
    (cd "$dl" && apt-get "${opts[@]}" source --download-only "lammps=$DEB_VERSION" >&2) || true
  fi
  echo "$ORIG_SHA256  $dl/$ORIG_TARBALL" | sha256sum -c --status ||
    { log "$ORIG_TARBALL missing or its sha256 is wrong"; exit 1; }
  log "unpacking source"
  rm -rf "$src.tmp" && mkdir -p "$src.tmp"
  tar -xJf "$dl/$ORIG_TARBALL" -C "$src.tmp"
  mv "$src.tmp/lammps-4Feb2025" "$src" && rmdir "$src.tmp"
}

[[ -f "$src/src/lammps.h" ]] || fetch_source

if [[ ! -f "$build/.complete" ]]; then
  log "building LAMMPS into $build (about 10 minutes on 2 cores)"
  rm -rf "$build"
  cmake -S "$src/cmake" -B "$build/build" "${CMAKE_OPTIONS[@]}" \
    -D CMAKE_INSTALL_PREFIX="$build" \
    -D CMAKE_INSTALL_RPATH="$build/lib" -D CMAKE_BUILD_RPATH="$build/build" \
    -D CMAKE_INSTALL_RPATH_USE_LINK_PATH=on >&2
  cmake --build "$build/build" -j"$(nproc)" >&2
  cmake --install "$build/build" >&2
  touch "$build/.complete"
fi
echo "LAMMPS_SOURCE_DIR=$src"
echo "LAMMPS_ROOT=$build"
