#!/usr/bin/env bash
# Installs the Debian 12 packages colibri builds against, if any is missing.
# Needs root (or sudo) only when something has to be installed.
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev libsundials-dev libceres-dev
  liburdfdom-dev liburdfdom-tools libtinyxml2-dev
  nlohmann-json3-dev libcli11-dev libmatio-dev pkg-config
  libgtest-dev libbenchmark-dev
  python3 python3-matplotlib python3-scipy python3-h5py
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "colibri: all build dependencies are installed"
  exit 0
fi
echo "colibri: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "colibri: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
