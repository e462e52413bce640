#!/bin/sh
# Installs what panelsim needs that this machine lacks, and nothing else: the Debian 12 packages
# below, then the npm packages of web/package-lock.json (three.js, which every replay.html
# inlines, and playwright-core, which drives Debian's chromium in the replay page's tests).
# Idempotent: a second run installs nothing. Run as root (or with sudo available).
set -eu
cd "$(dirname "$0")/.."
PACKAGES="cmake g++ make ccache pkg-config
  libeigen3-dev libyaml-cpp-dev liburdfdom-dev libassimp-dev nlohmann-json3-dev libcli11-dev
  libbullet-dev libbullet-extras-dev
  libopencv-dev libopencv-contrib-dev libpng-dev
  libompl-dev libfcl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev ompl-demos
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-numpy python3-pandas python3-statsmodels
  pybind11-dev python3-pybind11 python3-dev python3-pytest
  chromium
  clang libclang-rt-14-dev libfuzzer-14-dev
  slurm-wlm munge"
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
# Node.js 20 and npm come with the machine; Debian's own (Node 18) is the fallback where they do not.
command -v npm >/dev/null 2>&1 || missing="$missing nodejs npm"
if [ -z "$missing" ]; then
  echo "setup: every Debian package is installed"
else
  echo "setup: installing$missing"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing
fi
# The pinned npm packages, anew when the lock file is newer than what node_modules holds.
if [ ! -f web/node_modules/.package-lock.json ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  echo "setup: npm ci in web/ (three.js, playwright-core)"
  npm ci --prefix web --no-audit --no-fund
else
  echo "setup: web/node_modules matches web/package-lock.json"
fi
