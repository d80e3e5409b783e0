#!/usr/bin/env bash
# The main job on shipped data (data/trials/case1_synthetic, a six-camera synthetic trial with
# known truth): installs the dependencies, builds, then runs the chain a lab runs on a trial —
# calibrate the cameras from the calibration frame, track the four points through the videos from
# seeds in the first frame, reconstruct them in 3D, and compute the flight kinematics with the
# study's Fig. 4e — and finally simulates the study's Case 1 with the reduced model. Outputs go to
# out/example/. (Once `hoverlab replay` exists this becomes one replay of the shipped trial.)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
trial=data/trials/case1_synthetic
out=out/example
mkdir -p "$out"
hoverlab=build/app/hoverlab
echo "== hoverlab calibrate (DLT from the calibration frame)"
$hoverlab calibrate --object $trial/calibration/frame.csv --points $trial/calibration/cal_xypts.csv \
  --out $out/coefs.csv --refine --report $out/calibration.json
echo "== hoverlab track (six cameras, seeds in frame 1)"
$hoverlab track --trial $trial --seeds $trial/points/seeds.csv --out $out/tracked_xypts.csv
echo "== hoverlab reconstruct"
$hoverlab reconstruct --coefs $out/coefs.csv --points $out/tracked_xypts.csv --out $out/tracked_
echo "== hoverlab kinematics"
$hoverlab kinematics --xyzpts $out/tracked_xyzpts.csv --trial $trial/trial.json --out $out/kinematics
echo "== hoverlab simulate (the study's Case 1, reduced model)"
rm -rf $out/case1
$hoverlab simulate --scenario data/scenarios/case1.json --out $out/case1
echo "outputs in $out/ (compare $out/kinematics/kinematics.csv with $trial/truth/angles.csv)"
