#!/usr/bin/env bash
# The main job on shipped data: installs the dependencies, builds, then replays the shipped
# 20-wingbeat trial (data/trials/case1_20wb, six synthetic cameras with known truth) end to end —
# reconstruct the digitized points, kinematics, fit the sensory-motor controller, simulate the
# fitted model, gain and latency maps, experiment beside simulation through camera 1 — and writes
# the report to out/replay/report.html (numbers in out/replay/summary.json). Add --track to the
# replay line to track the points from the seeds in the videos first.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
build/app/hoverlab replay data/trials/case1_20wb --out out/replay
echo "report: out/replay/report.html (the trial's true controller: data/trials/case1_20wb/truth/truth.json)"
