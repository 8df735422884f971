#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
# Set up and run the whole test suite: C++ (GoogleTest via CTest, a release
# build and an ASan+UBSan build, warnings as errors) and Python (pytest).
# Exits non-zero if any part fails; ends with the wall time of each part.
# The LAMMPS suites run on $PALPHA_TEST_WORKERS pytest-xdist workers (default 2,
# one per core; 1 = sequential); the tier-2 LAMMPS build runs after the tier-1
# tests (doc/testing.md, "Run time").
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${PALPHA_VENV:-$ROOT/.venv}
WORKERS=${PALPHA_TEST_WORKERS:-2}
cd "$ROOT"

status=0
PART_NAMES=() PART_SECS=() PART_RESULTS=() CUR=""
end_part() {
  if [ -n "$CUR" ]; then PART_NAMES+=("$CUR"); PART_SECS+=($((SECONDS - CUR_T0))); PART_RESULTS+=("$CUR_RESULT"); fi
  CUR=""
}
part() { end_part; CUR=$1; CUR_T0=$SECONDS; CUR_RESULT=ok; echo; echo "######## $CUR"; }
summary() {
  end_part
  echo
  echo "run_tests: wall time of each part"
  local i
  for i in "${!PART_NAMES[@]}"; do
    printf '  %-46s %5d s  %s\n' "${PART_NAMES[$i]}" "${PART_SECS[$i]}" "${PART_RESULTS[$i]}"
  done
  printf '  %-46s %5d s  (%d min %02d s)\n' "total" "$SECONDS" $((SECONDS / 60)) $((SECONDS % 60))
}
run() { echo; echo "==== $*"; "$@" || { status=1; CUR_RESULT=FAILED; }; }
xdist() { [ "$WORKERS" -gt 1 ] && echo "-n $WORKERS --dist loadgroup"; }

part "setup (tools/setup.sh)"
if ! bash tools/setup.sh; then CUR_RESULT=FAILED; summary; echo "run_tests: setup failed"; exit 1; fi

T2LOG=$ROOT/build/tier2-build.log
mkdir -p build

part "C++ release build + ctest"
run cmake -S . -B build/tests -G Ninja -DPALPHA_BUILD_TESTS=ON -DCMAKE_BUILD_TYPE=Release
run cmake --build build/tests -j2
run ctest --test-dir build/tests -j2 --output-on-failure

part "C++ ASan+UBSan build + ctest"
run cmake -S . -B build/asan -G Ninja -DPALPHA_BUILD_TESTS=ON -DPALPHA_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
run cmake --build build/asan -j2
# the nvcc tests do not use the sanitizer flags; they ran in the release tree
run ctest --test-dir build/asan -j2 --output-on-failure -E nvcc

part "pytest unittest/python"
run "$VENV/bin/python" -m pytest -q -rs unittest/python
# the plugin itself under ASan + UBSan in real LAMMPS runs (tier 1)
part "ASan+UBSan LAMMPS smoke"
run bash tools/asan_lammps_smoke.sh
# LAMMPS-level tests of the plugin (tier 1: the PyPI wheel's lmp, MPICH ranks): the whole suite
part "tier-1 LAMMPS tests (unittest/lammps)"
# shellcheck disable=SC2046
run env PALPHA_STRICT=1 "$VENV/bin/python" -m pytest -q -rs $(xdist) --durations=25 unittest/lammps \
  --ignore=unittest/lammps/test_tier2_kokkos.py

# Tier 2: our plugin is built against the tier-2 LAMMPS and the tier-2 selection of the
# same LAMMPS tests (unittest/lammps/conftest.py, TIER2) runs through its lmp.
# Tier-2 LAMMPS (LAMMPS 4 Jul 2026 from Debian's source with KOKKOS + Open MPI),
# built once (~12-15 min on 2 cores) and cached under ~/.cache/lammps-palpha. In the
# foreground, after the tier-1 tests: built in the background beside them (nice 19)
# it slowed their MPI runs, whose ranks busy-wait, so much that tier 1 took 27 min
# instead of ~10 (doc/testing.md, "Run time").
part "tier-2 LAMMPS build"
t2ok=0
bash tools/tier2/build_lammps.sh > "$T2LOG" 2>&1 && t2ok=1
echo "==== tools/tier2/build_lammps.sh (log $T2LOG)"
cat "$T2LOG"
if [ $t2ok -eq 1 ]; then
  part "tier-2 plugin build"
  T2ENV=${PALPHA_T2_ENV:-${PALPHA_CACHE:-$HOME/.cache/lammps-palpha}/tier2.env}
  # shellcheck disable=SC1090
  source "$T2ENV"
  # the tier-2 LAMMPS runs on Open MPI: pin the plugin's MPI to it, so that
  # another MPI on the PATH (the MPICH wrappers of an activated tier-1 venv)
  # cannot be picked up (a plugin built on MPICH headers crashes in Open MPI)
  T2_MPICXX=$(command -v mpicxx.openmpi || true)
  run cmake -S . -B build/plugin-tier2 -G Ninja -DPALPHA_BUILD_PLUGIN=ON \
      -DLAMMPS_SOURCE_DIR="$PALPHA_T2_LAMMPS_SOURCE_DIR/src" -DLAMMPS_BUILD_DIR="$PALPHA_T2_LAMMPS_BUILD_DIR" \
      ${T2_MPICXX:+-DMPI_CXX_COMPILER="$T2_MPICXX"} \
      -DCMAKE_MODULE_LINKER_FLAGS=-Wl,--allow-shlib-undefined
  run cmake --build build/plugin-tier2
  part "tier-2 LAMMPS tests (selection)"
  # and its launcher: Open MPI's mpirun by absolute path when installed (a
  # bare "mpirun" may be MPICH's, first on the PATH of an activated venv)
  T2_MPIRUN=$PALPHA_T2_MPIRUN
  if command -v mpirun.openmpi > /dev/null; then
    T2_MPIRUN="$(command -v mpirun.openmpi) --allow-run-as-root --oversubscribe"
  fi
  # shellcheck disable=SC2046
  run env PALPHA_STRICT=1 PALPHA_LMP="$ROOT/tools/tier2/lmp" PALPHA_MPIRUN="$T2_MPIRUN" \
    PALPHA_PLUGIN_DIR="$ROOT/build/plugin-tier2" "$VENV/bin/python" -m pytest -q -rs $(xdist) --durations=25 \
    unittest/lammps --deselect unittest/lammps/test_plugin_tier1.py
else
  echo "run_tests: the tier-2 LAMMPS build failed (log above): no tier-2 tests"
  status=1; CUR_RESULT=FAILED
fi

summary
echo
if [ $status -eq 0 ]; then echo "run_tests: all parts passed"; else echo "run_tests: FAILURES (see above)"; fi
exit $status
