# Sourced by scripts/run and scripts/test: installs the Debian 12 packages the build needs when
# they are missing (as root, with apt-get), or says which ones to install and stops.
EVTOL_PACKAGES="cmake ninja-build g++ pkg-config libeigen3-dev libsuitesparse-dev libfmt-dev libspdlog-dev
  libtomlplusplus-dev libcli11-dev libvtk9-dev mpi-default-dev libgmsh-dev catch2 xvfb xauth"

evtol_missing_packages() {
  for p in $EVTOL_PACKAGES; do
    dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q 'install ok installed' || printf '%s ' "$p"
  done
}

evtol_ensure_packages() {
  missing=$(evtol_missing_packages)
  [ -z "$missing" ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "evtol: these Debian packages are missing: $missing" >&2
    echo "evtol: install them as root, then run this again:" >&2
    echo "  apt-get install --no-install-recommends $missing" >&2
    exit 1
  fi
  echo "evtol: installing Debian packages: $missing"
  export DEBIAN_FRONTEND=noninteractive
  # shellcheck disable=SC2086
  if ! apt-get install -y -q --no-install-recommends $missing; then
    apt-get update -q && apt-get install -y -q --no-install-recommends $missing
  fi
}

# Configure (once) and build the release preset.
evtol_build() {
  cd "$EVTOL_ROOT" || exit 1
  [ -f build/release/CMakeCache.txt ] || cmake --preset release
  cmake --build --preset release "$@"
}

# VTK renders figures through an X server; start a virtual one when there is none.
evtol_with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1080x24" "$@"; fi
}
