#!/usr/bin/env bash
# Installs symmat's build and test dependencies from Debian 12 packages. Non-interactive and
# idempotent: packages already present are left alone. Run as root (or through sudo).
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev libceres-dev libsuitesparse-dev libgoogle-glog-dev libgflags-dev
  libgtest-dev libbenchmark-dev
  liblbfgsb-dev libspectra-dev nlohmann-json3-dev
  libopenblas0-pthread
  gmsh tetgen gnuplot-nox
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_dependencies: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
