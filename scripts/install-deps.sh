#!/usr/bin/env bash
# Installs the Debian 12 packages that hoverlab's build and tests need. Idempotent: packages that
# are already installed are skipped, so the quick-start commands can run it every time.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev        # linear algebra (calib, model, flight)
  libceres-dev         # nonlinear least squares (calibration refinement, fitting)
  libcli11-dev         # command line of the hoverlab executable
  nlohmann-json3-dev   # JSON configs and summaries
  libgtest-dev libgmock-dev googletest  # unit and validation tests
  libbenchmark-dev     # benchmarks in tests/bench
  libgsl-dev           # splines and filters (kinematics)
  libmgl-dev           # MathGL 8: figures (PNG/SVG line plots, heat maps)
  libosmesa6-dev       # off-screen OpenGL for the renderer (Mesa's software rasteriser)
  libhypre-dev         # HYPRE Struct/PFMG, the Poisson solver compared against our multigrid (cfd)
  libopenmpi-dev openmpi-bin  # MPI: sweep cells split across ranks under mpirun
  # OpenCV 4.6, only the modules we use (images and video with FFmpeg); libopencv-dev would pull
  # in 590 MB of modules we do not need.
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
