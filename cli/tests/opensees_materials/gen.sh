#!/bin/sh
# Writes force_<case>.csv here from real OpenSees (OpenSeesRT, `pip install opensees`, the
# Tcl interpreter of OpenSees 3.7): runs mats.tcl in a scratch folder and keeps the element
# force column of each case with a header naming its source.
set -e
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
cd "$tmp"
python -m opensees "$here/mats.tcl" > log.txt 2>&1
version=$(python -c 'import importlib.metadata as m; print(m.version("opensees"))')
for f in force_*.txt; do
  out="$here/${f%.txt}.csv"
  echo "# produced by OpenSeesRT (opensees $version) with cli/tests/opensees_materials/gen.sh" > "$out"
  echo "# column: force on node 2 of zeroLength 1 per committed step (mats.tcl case $(basename ${f#force_} .txt))" >> "$out"
  awk '{print $2}' "$f" >> "$out"
done
rm -rf "$tmp"
