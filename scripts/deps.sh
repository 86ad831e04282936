# Sourced by scripts/run and scripts/test: installs the Debian 12 packages the build needs when
# they are missing (as root, with apt-get), or says which ones to install and stops.
EVTOL_PACKAGES="cmake ninja-build g++ pkg-config libeigen3-dev libsuitesparse-dev libfmt-dev libspdlog-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libvtk9-dev mpi-default-dev libgmsh-dev catch2 xvfb xauth"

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

# The sanitizers' pass of the test command (docs/reliability.md): the `asan` preset
# (AddressSanitizer + UBSan, Debug) builds the libraries' and the app core's unit-test programs
# and runs them. Left out, to keep the whole test command within its time: the command-line tests
# (the `evtol` program), the coupled CFD flights (fsi_coupled_tests) and the grid generation
# (grid_mesh_tests), and the six unit tests that take over 20 s each under the sanitizers (EVTOL_
# ASAN_SLOW: 24 s to 6 min each, 14 minutes together, measured); the code they run is in large
# part the same that the other tests of these programs exercise.
EVTOL_ASAN_PROGRAMS="rigid_tests control_tests mgfv_tests sliding_tests flight_tests grid_layout_tests io_tests app_tests fsi_tests"
EVTOL_ASAN_SLOW="the flux level damps an unresolved acoustic wave|the implicit inner schemes and the Runge-Kutta march converge|a uniform flow stays uniform to round-off on a deforming, rotating tetrahedral|the aircraft's interfaces close while the rotors spin|a step that starts below the floor keeps|in a closed box the totals change only by"
evtol_asan_tests() {
  cd "$EVTOL_ROOT" || exit 1
  [ -f build/asan/CMakeCache.txt ] || cmake --preset asan -DEVTOL_BUILD_BENCH=OFF
  # shellcheck disable=SC2086
  cmake --build --preset asan --target $EVTOL_ASAN_PROGRAMS
  evtol_with_display ctest --preset asan -j2 -L unit -R "^($(echo $EVTOL_ASAN_PROGRAMS | tr ' ' '|')):" \
    -E "$EVTOL_ASAN_SLOW"
}

# The fuzz targets' 30-second smoke runs (scripts/fuzz), when clang is there; libFuzzer, clang's
# sanitizer runtimes and its OpenMP come from Debian (installed as root when missing; when they
# cannot be installed the pass is skipped, saying so).
EVTOL_FUZZ_PACKAGES="libfuzzer-14-dev libclang-rt-14-dev libomp-14-dev"
evtol_fuzz_smoke() {
  if ! command -v clang++ > /dev/null 2>&1; then
    echo "evtol: no clang++, so no fuzz smoke runs (install clang for them)"
    return 0
  fi
  missing=""
  for p in $EVTOL_FUZZ_PACKAGES; do
    dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
  done
  if [ -n "$missing" ]; then
    if [ "$(id -u)" -ne 0 ]; then
      echo "evtol: no fuzz smoke runs: install$missing (as root) for them"
      return 0
    fi
    export DEBIAN_FRONTEND=noninteractive
    # shellcheck disable=SC2086
    if ! apt-get install -y -q --no-install-recommends $missing; then
      if ! { apt-get update -q && apt-get install -y -q --no-install-recommends $missing; }; then
        echo "evtol: no fuzz smoke runs: could not install$missing"
        return 0
      fi
    fi
  fi
  "$EVTOL_ROOT/scripts/fuzz" 30
}
