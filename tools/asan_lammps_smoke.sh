#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
# The plugin under ASan + UBSan in real LAMMPS runs (tier 1): the sanitizer
# runtimes are preloaded into the wheel's lmp, which is not instrumented
# itself; leak checking is off (LAMMPS and MPICH keep allocations to exit).
# Runs the planar-compaction example (coarse) with each closure, on 1 and 2
# MPI ranks, a write_restart/read_restart cycle, and a scene with strength
# (solid and porous, Collins yield) on 2 ranks. Exits non-zero on any
# sanitizer report or LAMMPS error.
# Run time (doc/testing.md, "Run time"): the plugin is built at -O1 (-g kept:
# ASan's own recommendation for usable speed with exact reports; -O0 ran
# 4 times slower), the example runs stop at 1.5 us (the code paths of the
# 3.5 us example are all reached by then: crushing, elastic branch, write_dump and
# the loop of runs), and the 1-rank checks run two at a time (2 cores);
# each check prints its wall time.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${PALPHA_VENV:-$ROOT/.venv}
PY="$VENV/bin/python"
BUILD="$ROOT/build/plugin-asan"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DPALPHA_BUILD_PLUGIN=ON -DPython_EXECUTABLE="$PY" -DCMAKE_BUILD_TYPE=Debug \
  "-DCMAKE_CXX_FLAGS=-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
  "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
cmake --build "$BUILD"
LMP=$("$PY" -c "import lammps, os; print(os.path.join(os.path.dirname(lammps.__file__), 'lmp'))")
export LD_PRELOAD="$(g++ -print-file-name=libasan.so):$(g++ -print-file-name=libubsan.so)"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
# (PALPHA_ASAN_PLUGIN_DIR: another plugin directory, to see this script fail without the plugin)
export LD_LIBRARY_PATH="$VENV/lib" LAMMPS_PLUGIN_PATH="${PALPHA_ASAN_PLUGIN_DIR:-$BUILD}" LAMMPS_POTENTIALS="$ROOT/potentials"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
check() {    # name, command...
  local name=$1 t0=$SECONDS; shift
  if ! "$@" > "$name.out" 2>&1 || grep -qE "runtime error|AddressSanitizer|ERROR" "$name.out"; then
    echo "asan smoke: $name FAILED"; tail -40 "$name.out"; exit 1
  fi
  echo "asan smoke: $name ok ($((SECONDS - t0)) s)"
}
wait_all() {  # pids of checks started with &: fails the smoke if any failed
  local rc=0 p
  for p in "$@"; do wait "$p" || rc=1; done
  [ $rc -eq 0 ] || exit 1
}
EX="$ROOT/examples/planar-compaction/in.planar-compaction"
SNAP=(-var snap 1.0e-6 1.5e-6)   # two of the example's five snapshots (1.5 of 3.5 us)
check "example-newton" "$LMP" -in "$EX" -var dx 2e-4 -var closure newton "${SNAP[@]}" -var out pnewton -log none -nocite & a=$!
check "example-bisection" "$LMP" -in "$EX" -var dx 2e-4 -var closure bisection "${SNAP[@]}" -var out pbisection -log none -nocite & b=$!
wait_all $a $b
sed -e 's/^variable    snap index.*/variable    snap index 1.0e-6/' "$EX" > in.first
printf 'write_restart half.restart\n' >> in.first
check "example-rate" "$LMP" -in "$EX" -var dx 2e-4 -var closure rate "${SNAP[@]}" -var out prate -log none -nocite & a=$!
check "restart-write" "$LMP" -in in.first -var dx 2e-4 -var out r1 -log none -nocite & b=$!
wait_all $a $b
check "example-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in "$EX" -var dx 2e-4 "${SNAP[@]}" -var out p2 -log none -nocite
cat > in.second <<IN
units si
read_restart half.restart
neighbor 4.0e-5 bin
fix integrate all sph/palpha
fix drive piston setforce 0.0 0.0 0.0
compute state all sph/palpha/atom pressure alpha sound rho e
run 100
IN
check "restart-read" "$LMP" -in in.second -log none -nocite
# strength: a solid and a porous material with a shear modulus and yield,
# colliding, on 2 ranks (stress fields sent to ghosts, gradient sums back)
"$PY" - "$ROOT/potentials" <<'PY'
import sys
pots = sys.argv[1]
out = ["# DATE: 2026-12-15 UNITS: si CONTRIBUTOR: asan smoke CITATION: none"]
for fname, name, new in (("solids.palpha", "aluminium", "al_s"), ("porous.palpha", "porous_aluminium", "pal_s")):
    t = open(f"{pots}/{fname}").read()
    i = t.index(f"material {name}\n")
    out.append(t[i:t.index("\nend", i)].replace(f"material {name}", f"material {new}")
               + "\n  shear_modulus 2.6e10\n  yield collins\n  Y0 1e7\n  mu_i 1.2\n  mu_d 0.6\n  Y_M 3e8\nend")
open("strength.palpha", "w").write("\n".join(out) + "\n")
PY
cat > in.strength <<IN
units si
atom_style atomic
boundary f p p
lattice sc 2.0e-4 origin 0.5 0.5 0.5
region box block -12 24 0 4 0 4
create_box 2 box
region a block -12 0 0 4 0 4
region b block 0 12 0 4 0 4
create_atoms 1 region a
create_atoms 2 region b
group a type 1
group b type 2
mass 1 2.16e-8
mass 2 1.694e-8
neighbor 4.0e-5 bin
pair_style sph/tillotson/palpha
pair_coeff * * strength.palpha al_s pal_s
pair_coeff * * h 2.6e-4
fix integrate all sph/palpha
velocity a set 200.0 0 0 units box
compute st all sph/palpha/atom von_mises plastic_strain yielded sxx
thermo 50
run 200
IN
check "strength-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in in.strength -log none -nocite
# damage and fragments: a stretched basalt bar with Weibull flaws breaks, on 2
# ranks, through a restart (the per-atom flaw records) and the fragment search
"$PY" - "$ROOT/potentials" <<'PY'
import sys
t = open(f"{sys.argv[1]}/solids.palpha").read()
i = t.index("material basalt\n")
blk = t[i:t.index("\nend", i)].replace("material basalt", "material basalt_d")
blk = "\n".join(l for l in blk.splitlines() if not l.strip().startswith("weibull_"))    # the smoke's own flaws
open("damage.palpha", "w").write("# DATE: 2026-12-15 UNITS: si CONTRIBUTOR: asan smoke CITATION: none\n" + blk
    + "\n  shear_modulus 2.27e10\n  yield von_mises\n  Y0 3.5e9\n  weibull_k 1e29\n  weibull_m 9\nend\n")
PY
cat > in.damage <<IN
units si
atom_style atomic
boundary f p p
atom_modify map array
lattice sc 1e-4 origin 0.5 0.5 0.5
region box block -80 80 0 4 0 4
region body block -60 60 0 4 0 4
create_box 1 box
create_atoms 1 region body
mass 1 2.7e-9
neighbor 4.0e-5 bin
pair_style sph/tillotson/palpha porosity none
pair_coeff * * damage.palpha basalt_d
pair_coeff * * h 1.3e-4
fix integrate all sph/palpha
fix dmg all sph/damage seed 5 dlimit 0.3
velocity all ramp vx -150 150 x -0.006 0.006 units box
compute frag all sph/fragments
compute st all sph/palpha/atom damage pressure
thermo_style custom step f_dmg[1] f_dmg[3] c_frag[1] c_frag[3]
thermo 100
run 300
write_restart dmg.restart
IN
check "damage-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in in.damage -log none -nocite
cat > in.damage2 <<IN
units si
read_restart dmg.restart
neighbor 4.0e-5 bin
fix integrate all sph/palpha
fix dmg all sph/damage seed 5
compute frag all sph/fragments
thermo_style custom step f_dmg[1] c_frag[1]
dump t all local 100 frag.dump c_frag[1] c_frag[2] c_frag[3]
run 100
IN
check "damage-restart" "$VENV/bin/mpiexec" -n 2 "$LMP" -in in.damage2 -log none -nocite
# growth grady-kipp: the batched flaw draws, the crack sums and their restart record
sed -e 's/fix dmg all sph\/damage seed 5 dlimit 0.3/fix dmg all sph\/damage seed 5 dlimit 0.3 growth grady-kipp/' \
    -e 's/dmg.restart/dmg_gk.restart/' in.damage > in.damage_gk
check "damage-gk-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in in.damage_gk -log none -nocite
sed -e 's/fix dmg all sph\/damage seed 5$/fix dmg all sph\/damage seed 5 growth grady-kipp/' \
    -e 's/dmg.restart/dmg_gk.restart/' in.damage2 > in.damage2_gk
check "damage-gk-restart" "$VENV/bin/mpiexec" -n 2 "$LMP" -in in.damage2_gk -log none -nocite
# per-atom h: the example with every pair option on 2 ranks (size list, rebuild
# trigger, h sent to ghosts), and the damage bar with fragments through a restart
check "example-hvar-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in "$EX" -var dx 2e-4 "${SNAP[@]}" \
    -var popts "h variable h_max 4e-4 correction yes balsara yes" -var out pv -log none -nocite
sed -e 's/^atom_style atomic/atom_style sphere/' -e 's/^mass 1 2.7e-9/set type 1 mass 2.7e-9/' \
    -e 's/^pair_style sph\/tillotson\/palpha porosity none/pair_style sph\/tillotson\/palpha porosity none h variable h_max 2e-4/' \
    -e 's/dmg.restart/dmg_hv.restart/' in.damage > in.damage_hv
grep -q "h variable" in.damage_hv && grep -q "atom_style sphere" in.damage_hv || { echo "asan smoke: damage-hvar input not built"; exit 1; }
check "damage-hvar-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in in.damage_hv -log none -nocite
sed -e 's/dmg.restart/dmg_hv.restart/' in.damage2 > in.damage2_hv
check "damage-hvar-restart" "$VENV/bin/mpiexec" -n 2 "$LMP" -in in.damage2_hv -log none -nocite
# density summation (its pre-pass, reverse communication and h sent first) on 2 ranks,
# with per-atom h and with fixed h
check "example-sum-hvar-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in "$EX" -var dx 2e-4 "${SNAP[@]}" \
    -var popts "density summation h variable h_max 4e-4" -var out ps -log none -nocite
check "example-sum-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in "$EX" -var dx 2e-4 "${SNAP[@]}" \
    -var popts "density summation" -var out pf -log none -nocite
# compaction fronts: the loading modulus and the compacted flag sent to ghosts, the split
# pair terms, with the correction (its branch takes the weights too) and with per-atom h
check "example-front-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in "$EX" -var dx 2e-4 "${SNAP[@]}" \
    -var popts "split stiffness compacted_viscosity 8 correction yes" -var out pk -log none -nocite
check "example-front-hvar-2ranks" "$VENV/bin/mpiexec" -n 2 "$LMP" -in "$EX" -var dx 2e-4 "${SNAP[@]}" \
    -var popts "split stiffness compacted_viscosity 8 h variable h_max 4e-4" -var out pkh -log none -nocite
echo "asan smoke: all passed"
