#!/bin/sh
# Installs the Debian 12 packages panelsim needs that this machine lacks, and nothing else.
# Idempotent: a second run installs nothing. Run as root (or with sudo available).
set -eu
PACKAGES="cmake g++ make ccache pkg-config
  libeigen3-dev libyaml-cpp-dev liburdfdom-dev libassimp-dev nlohmann-json3-dev libcli11-dev
  libbullet-dev libbullet-extras-dev
  libopencv-dev libopencv-contrib-dev
  libompl-dev libfcl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev ompl-demos
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-numpy python3-pandas python3-statsmodels"
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
  echo "setup: every package is installed"
  exit 0
fi
echo "setup: installing$missing"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing
