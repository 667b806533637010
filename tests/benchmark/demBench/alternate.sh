#!/bin/bash
#------------------------------------------------------------------------------
# Two engines timed on one bed, alternated on one core (the order swapped
# each pair), for machines whose speed drifts within minutes: medians of
# the rates and of the pair loop's CPU time, and how many pairs each won.
#   alternate.sh OLD_LIBDIR OLD_DEMBENCH PAIRS STEPS [demBench options]
# OLD_LIBDIR holds the old libdemSolver.so (put before LD_LIBRARY_PATH),
# OLD_DEMBENCH the demBench built with it (a demCloud layout change needs
# both); the new engine is the demBench of the sourced etc/bashrc.
# Example (in a folder with the bed's STL):
#   alternate.sh /tmp/old/lib /tmp/old/demBench 12 400 -bed hopper
#------------------------------------------------------------------------------
[ $# -ge 4 ] || { sed -n 3,11p "$0"; exit 1; }
oldLib=$1; oldBin=$2; nPairs=$3; steps=$4; shift 4
command -v demBench > /dev/null || { echo "source etc/bashrc first"; exit 1; }
out=$(mktemp -d)
lp=$LD_LIBRARY_PATH
field() { grep -o "$1=[0-9.e+-]*" "$2" | cut -d= -f2; }
for k in $(seq 1 "$nPairs"); do
    order="new old"; [ $((k % 2)) = 0 ] && order="old new"
    for v in $order; do
        if [ "$v" = old ]; then
            LD_LIBRARY_PATH=$oldLib:$lp taskset -c 0 "$oldBin" "$@" \
                -steps "$steps" > "$out/run.log" 2>&1
        else
            taskset -c 0 demBench "$@" -steps "$steps" > "$out/run.log" 2>&1
        fi || { tail "$out/run.log"; exit 1; }
        echo "$k $v $(field particleStepsPerCpuSecond "$out/run.log")" \
             "$(field cpuPairs "$out/run.log")" >> "$out/rates"
    done
done
/usr/bin/python3 - "$out/rates" <<'EOF'
import math, statistics as st, sys
r = {'old': {}, 'new': {}}
for line in open(sys.argv[1]):
    k, v, rate, pairs = line.split()
    r[v][k] = (float(rate), float(pairs))
ks = sorted(r['old'], key=int)
rate = [r['new'][k][0]/r['old'][k][0] for k in ks]
loop = [r['old'][k][1]/r['new'][k][1] for k in ks]
print('alternate: %d pairs; rate old %.3g new %.3g (medians); new/old rate '
      'median %.3f, geometric mean %.3f; pair loop old/new time median %.3f; '
      'new faster in %d' % (
          len(ks), st.median(x[0] for x in r['old'].values()),
          st.median(x[0] for x in r['new'].values()), st.median(rate),
          math.exp(sum(map(math.log, rate))/len(rate)), st.median(loop),
          sum(x > 1 for x in rate)))
EOF
rm -rf "$out"
