#!/bin/sh
# Optional test (registered only when Blender is installed): a simulated session imported through
# rehabmotion-cli, exported as BVH, and imported by Blender's own BVH importer
# (export_blender_import.py checks the armature, the frame count and that the arm moves).
set -eu
cli="$1"
here="$(dirname "$0")"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
"$cli" simulate --exercise elbow_flexion --duration-s 8 --nodes arm --output "$dir/raw.csv" \
    --seed 6 > /dev/null
"$cli" --database "$dir/db.sqlite" patient add --id BL-1 --name "Blender Test" \
    --height-cm 170 > /dev/null
id="$("$cli" --database "$dir/db.sqlite" import --patient BL-1 --input "$dir/raw.csv" 2>/dev/null)"
"$cli" --database "$dir/db.sqlite" export --session "$id" --format bvh --output "$dir/s.bvh" \
    > /dev/null
blender -b --factory-startup --python-exit-code 1 --python "$here/export_blender_import.py" \
    -- "$dir/s.bvh"
