#!/usr/bin/env bash
# The main job on shipped data: installs the dependencies, builds, then calibrates the example
# rig from its calibration frame, reconstructs the example trial and computes its flight
# kinematics (with the Fig. 4e-style figure), writing into out/example/.
# (Once `hoverlab replay` exists this becomes a replay of the shipped trial.)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
example=data/examples/calibration
out=out/example
mkdir -p "$out"
hoverlab=build/app/hoverlab
echo "== hoverlab calibrate"
$hoverlab calibrate --object $example/frame.csv --points $example/cal_xypts.csv --out $out/coefs.csv \
  --refine --report $out/calibration.json
echo "== hoverlab reconstruct"
$hoverlab reconstruct --coefs $out/coefs.csv --points $example/trial_xypts.csv --out $out/trial_
echo "== hoverlab camera"
$hoverlab camera --coefs $out/coefs.csv
echo "== hoverlab kinematics"
$hoverlab kinematics --xyzpts $out/trial_xyzpts.csv --fps 1000 --out $out/kinematics
echo "outputs in $out/"
