#!/usr/bin/env bash
# The scaling sweep of benches/README.md ("Scaling with model size"): frame3d.tcl with
# NX = NY = n bays and NZ = 2n stories (free DOF 6 (n+1)^2 2n), elastic and fiber, through
# `seisfe run` and, up to OPENSEES_MAX_N (and within OPENSEES_TIMEOUT s a run), OpenSees on
# the same script. One line of JSON per run of the comparison goes to $JSON
# (default scaling.jsonl); `scaling_table.py $JSON` prints the table and the fitted exponents.
#   SEISFE=target/release/seisfe OPENSEES_PYTHON=/root/.venv-opensees/bin/python \
#     KINDS="elastic fiber" SIZES="4 6 9 13 19 25" benches/opensees/scaling.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
json=${JSON:-scaling.jsonl}
seisfe=${SEISFE:-target/release/seisfe}
python=${OPENSEES_PYTHON:-python3}
max_n=${OPENSEES_MAX_N:-13}
timeout=${OPENSEES_TIMEOUT:-600}
# steps of the transient phase per size (time per step is the later steps' mean)
steps_for() { if (($1 <= 9)); then echo 11; elif (($1 <= 13)); then echo 6; else echo 3; fi; }
for kind in ${KINDS:-elastic fiber}; do
    for n in ${SIZES:-4 6 9 13 19 25}; do
        skip=(); runs=1
        ((n > max_n)) && skip=(--skip-opensees)
        ((n <= 6)) && runs=2
        echo "== $kind n=$n load $(cut -d' ' -f1-3 /proc/loadavg)"
        nice -n 10 python3 "$here/time_tcl.py" "$here/frame3d.tcl" KIND="$kind" NX="$n" NY="$n" \
            NZ=$((2 * n)) STEPS="$(steps_for "$n")" GRAV=1 SYSTEM="${SYSTEM:-UmfPack}" \
            ELEMENT="${FIBER_ELEMENT:-dispBeamColumn}" \
            --seisfe "$seisfe" --opensees "$python" --runs "$runs" --timeout "$timeout" \
            --json "$json" "${skip[@]}"
    done
done
