#!/usr/bin/env bash
# The demo on the embedded data (data/): segments every bundled frame, writes
# the segmentation files and label pictures under out/demo/, prints a table of
# regions per frame with timings and a summary per class; then runs the
# folder-based split experiment with the recommended configuration, the
# multi-class tree of specs/tree7.b (experiments/experiments.pl,
# `demo`), prints each class's rules and the tables, and writes the HTML report.
set -euo pipefail
root="${PLOCRL_ROOT:?run through ./plocrl demo}"
build="${PLOCRL_BUILD_DIR:-$root/build}"
out="$root/out/demo"
mkdir -p "$out/scenes" "$out/objects"

# The planar defaults, as measured on the desk; the wall behind it (1.2 to
# 1.5 m) comes in strips with them, and whole with --preset kinect_far.
echo "== desk scenes (uw-scenes/table_1, min region base 175; the wall comes in strips, --preset kinect_far keeps it whole) =="
"$build/bin/plocrl-segment" --camera kinect --min-region-base 175 --out "$out/scenes" \
  "$root"/data/uw-scenes/table_1/*_depth.png

echo
echo "== object crops (uw-objects, min region base 10 as report 7.1) =="
mapfile -t crops < <(find "$root/data/uw-objects" -name '*_depthcrop.png' | sort)
"$build/bin/plocrl-segment" --camera kinect --min-region-base 10 --out "$out/objects" "${crops[@]}" \
  | tee "$out/objects/table.txt"

echo
echo "== per class: frames, mean regions, mean ms =="
awk 'NR > 1 { cls = $1; sub(/_[0-9]+_[0-9]+_[0-9]+$/, "", cls); n[cls]++; r[cls] += $3; t[cls] += $4 }
     END { for (c in n) printf "%-14s %4d %6.2f %7.2f\n", c, n[c], r[c] / n[c], t[c] / n[c] }' \
  "$out/objects/table.txt" | sort
echo
echo "pictures and .seg files: $out"

echo
echo "== learning: folder-based split, the multi-class tree of specs/tree6.b (experiment 'demo') =="
"$root/plocrl" learn --experiment demo --fresh
"$root/plocrl" report "$out/learn"
