#!/usr/bin/env bash
# Installs every Debian package flypath needs to build, test, render and
# assemble. This is the one place that lists them. Idempotent: packages that
# are already installed are skipped, and apt is not touched when none is
# missing. Run as root on Debian 12.
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ pkg-config
  # libraries
  libglm-dev libyaml-cpp-dev libopenimageio-dev libcli11-dev libpng-dev nlohmann-json3-dev
  # tests and benchmarks
  catch2 libbenchmark-dev
  # the scripts flypath writes, checked as sh and YAML (tests/scripts.cmake)
  shellcheck python3-yaml
  # the report page's browser tests (tests/report_page_test.py: python3 drives chromium)
  chromium python3
  # fuzzing (fuzz/run.sh: clang with libFuzzer and the sanitizer runtimes)
  clang libclang-rt-14-dev
  # rendering and assembly
  povray povray-includes openimageio-tools fonts-dejavu-core ffmpeg
  # the lens test on POV-Ray's own chess2.pov (tests/lens/chess2_test.py, issue 24)
  povray-examples
  # the blur-disc, streak and sharpness measurements (tests/lens/*.py, tests/motion_blur/*.py
  # read the frames with PIL and measure them with numpy)
  python3-numpy python3-pil
  # render farms (tests/slurm_test.sh starts a single-node cluster: scripts/slurm_cluster.sh)
  slurm-wlm munge
  # Blender scenes, export round trips and import (issue 13)
  blender
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: must run as root to install packages (try: sudo $0)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
