#!/bin/bash
#------------------------------------------------------------------------------
# The same hopper bed timed in LIGGGHTS 3.8 and in demBench, interleaved, one
# core each: the hopper at rest (gate closed) and its discharge (gate open,
# particles leaving at z = -2 cm). Prints the particle-steps per CPU second of
# both codes and their ratio for each repetition.
#
#   hopperSideBySide.sh PROJECT_CHECKOUT RUN_DIR [REPS]
#   env: NREST (steps at rest, 5000), NDIS (discharge steps, 20000),
#        PEERS (../shared/peers of the checkout)
#
# The bed: demBench's hopper bed (15540 beads of 0.68 mm placed at random and
# settled by demBench in this STL, cached in RUN_DIR/cache), written as a
# LIGGGHTS data file (checkpointToData.py). A bed settled in another
# triangulation is not at rest in this one. The STL
# is the 5760-triangle hopper of PEERS/liggghts-hopper/gen_hopper_stl.py (the
# seed's geometry; LIGGGHTS refuses the seed's 384-triangle STL with its long
# cone triangles), used by both codes. Physics: in.hopperBench (the same as
# demBench's: kn 250 N/m, kt 2/7 kn, e 0.5, friction 0.5, tangential history,
# dt = 1/20 of the undamped bead-bead collision time, skin 0.204 mm).
# CPU seconds: LIGGGHTS' process (user + sys) less that of the same input run
# for 0 steps (reading, set-up); demBench's own CPU time of its timed loop.
# LIGGGHTS' particle-steps: the sum over the steps of its atom count (thermo
# every 100 steps, trapezoidal); demBench's: the particles present at each
# step.
#------------------------------------------------------------------------------
[ $# -ge 2 ] || { sed -n 3,12p "$0"; exit 1; }
P=$(cd "$1" && pwd) || exit 1
. "$P/etc/bashrc" > /dev/null
set -u
mkdir -p "$2" && RUN=$(cd "$2" && pwd) || exit 1
REPS=${3:-1}
NREST=${NREST:-5000}; NDIS=${NDIS:-20000}
PEERS=${PEERS:-$P/../shared/peers}
D=$(cd "$(dirname "$0")" && pwd)
command -v liggghts > /dev/null || { echo "no liggghts on PATH" 1>&2; exit 1; }
command -v demBench > /dev/null || { echo "no demBench (build the project)" 1>&2; exit 1; }
cd "$RUN" || exit 1

# 1. STL, bed (cached by demBench), LIGGGHTS data file
mkdir -p constant/triSurface cache
[ -f constant/triSurface/hopper.stl ] || \
    /usr/bin/python3 "$PEERS/liggghts-hopper/gen_hopper_stl.py" constant/triSurface/hopper.stl 72 \
    > log.stl || exit 1
CACHE=cache/demBench_hopper_15540.h5
[ -f "$CACHE" ] || demBench -bed hopper -cache cache -steps 1 > log.settle 2>&1 || exit 1
[ -f bed.data ] || /usr/bin/python3 "$D/checkpointToData.py" "$CACHE" bed.data > log.data || exit 1
# dt: 1/20 of pi sqrt(m*/kn), m* = m/2 of a 0.68 mm bead of 2500 kg/m^3
DT=$(python3 -c "import math; m=2500*math.pi/6*0.68e-3**3; print('%.6g' % (math.pi*math.sqrt(m/2/250)/20))")

cpuOf() { awk '{print $1 + $2}' "$1"; }

# LIGGGHTS: label nsteps gate -> "cpuSeconds particleSteps"
ligRun() {
    local o=lig_$1
    /usr/bin/time -f "%U %S %M" -o "$o.time" liggghts -in "$D/in.hopperBench" -var data bed.data \
        -var stl constant/triSurface/hopper.stl -var dt "$DT" -var nsteps "$2" -var gate "$3" \
        -log "$o.log" > "$o.out" 2>&1 || { tail "$o.out" 1>&2; return 1; }
    /usr/bin/time -f "%U %S %M" -o "$o.time0" liggghts -in "$D/in.hopperBench" -var data bed.data \
        -var stl constant/triSurface/hopper.stl -var dt "$DT" -var nsteps 0 -var gate "$3" \
        -log "$o.log0" > "$o.out0" 2>&1 || return 1
    # sum of the atom counts over the timed steps (the thermo of the second run)
    local ps
    ps=$(awk '/^ *Step +Atoms +KinEng *$/ {k=1; next} k && $1 ~ /^[0-9]+$/ && NF==3 {
            if (have) s += 0.5*($2 + a)*($1 - st); st=$1; a=$2; have=1 } END {print s}' "$o.log")
    echo "$(python3 -c "print($(cpuOf "$o.time") - $(cpuOf "$o.time0"))") $ps"
}

# demBench: label bed nsteps -> "cpuSeconds particleSteps"
demRun() {
    local o=dem_$1
    /usr/bin/time -f "%U %S %M" -o "$o.time" demBench -bed "$2" -steps "$3" -cache cache \
        > "$o.log" 2>&1 || { tail "$o.log" 1>&2; return 1; }
    local line; line=$(grep "^demBench-result" "$o.log")
    local cpu; cpu=$(echo "$line" | tr ' ' '\n' | sed -n 's/^cpuSeconds=//p')
    local rate; rate=$(echo "$line" | tr ' ' '\n' | sed -n 's/^particleStepsPerCpuSecond=//p')
    echo "$cpu $(python3 -c "print($rate*$cpu)")"
}

report() {  # name "ligCpu ligPs" "demCpu demPs"
    python3 - "$@" <<'EOF'
import sys
name, (lc, lp), (dc, dp) = sys.argv[1], map(float, sys.argv[2].split()), map(float, sys.argv[3].split())
print("hopperSideBySide-result bed=%s liggghtsCpuSeconds=%.2f liggghtsParticleSteps=%.6g "
      "liggghtsPerCpuSecond=%.4g demBenchCpuSeconds=%.2f demBenchParticleSteps=%.6g "
      "demBenchPerCpuSecond=%.4g ratio=%.3f" % (name, lc, lp, lp/lc, dc, dp, dp/dc, (dp/dc)/(lp/lc)))
EOF
}

echo "hopperSideBySide: $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg), dt $DT, $(grep -m1 'model name' /proc/cpuinfo)"
for rep in $(seq 1 "$REPS"); do
    L=$(ligRun rest_$rep "$NREST" 1) || exit 1
    B=$(demRun rest_$rep hopper "$NREST") || exit 1
    report "hopper rep=$rep" "$L" "$B"
    L=$(ligRun discharge_$rep "$NDIS" 0) || exit 1
    B=$(demRun discharge_$rep discharge "$NDIS") || exit 1
    report "discharge rep=$rep" "$L" "$B"
done
echo "hopperSideBySide: done $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg)"
