#!/bin/bash
# Rewrites tests/golden/*.golden from the current build: run only when results change on
# purpose, and say why in the commit. Usage: tests/golden/make_references.sh [build/release]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin="${1:-build/release}/tools/spinflate"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ref() {  # ref NAME ARGS...: run scenarios/NAME.yaml, keep what ARGS select
  local name=$1
  shift
  "$bin" run "scenarios/$name.yaml" -o "$work/$name.h5" > "$work/$name.log" 2>&1 || { cat "$work/$name.log"; exit 1; }
  /usr/bin/python3 tools/golden_reference.py "$work/$name.h5" --scenario "scenarios/$name.yaml" "$@" \
    -o "tests/golden/$name.golden"
  echo "tests/golden/$name.golden"
}
modal="--numbers /modal/frequency_hz all 1e-9 --strings /modal/label all"
sweep="--numbers /sweep/frequency_hz all 1e-6 --numbers /sweep/spin_rad_s all 1e-12
       --numbers /sweep/pressure_pa all 1e-12 --numbers /sweep/events/parameter all 1e-6
       --strings /sweep/events/kind all --strings /sweep/label all"
# Transients are reproducible to their integration error, not to round-off: once one step
# decision flips, the runs differ by what rtol and atol let through. Measured by rerunning each
# with atol_position 10 % larger (a far larger perturbation than round-off), largest difference
# relative to the dataset's largest value:
#   inflation   strain energy 6.8e-5 (positions differ by ~atol during the ramp), final
#               displacement 3.9e-11 (both runs settle on the equilibrium);
#   overpressure strain energy 7.0e-5; kinetic energy, spin and H_z 1e-2 to 2e-2: the run's H_z
#               drifts by up to 1.2 % (its /transient/angular_momentum_error), differently in each
#               run, so those are not kept;
#   spinup      strain 2.5e-4, kinetic 1.8e-4, spin 1.5e-4, H_z 1.5e-4.
# Kept at about 8x those (and never tighter than 1e-3). The inflation neither spins (its spin and H_z
# are round-off) nor moves fast (its 1e-9 J kinetic energy is made of index-3 velocities, which are
# outside the error test).
transient() {  # transient TOL: the schedule exact, the pressure and strain energy at TOL
  echo "--numbers /transient/time all 1e-12 --numbers /transient/pressure_pa all 1e-12
        --numbers /transient/energy/strain all $1"
}
spinning="--numbers /transient/energy/kinetic all 2e-3 --numbers /transient/spin_rate_rad_s all 2e-3
          --numbers /transient/angular_momentum_z all 2e-3"
ref free_tube $modal
ref coupled_tube $modal
ref spin_sweep $sweep
ref pressure_sweep $sweep
ref inflation $(transient 1e-3) --numbers /transient/node_position change 1e-6 --strings /transient/events/name all
ref overpressure $(transient 1e-3) --strings /transient/events/name all
# (the spin-up's frame re-bases fire on the frame angle, at times that move with the run.)
ref spinup $(transient 2e-3) $spinning
