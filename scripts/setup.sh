#!/usr/bin/env bash
# Installs the Debian packages aerocosim needs to build, test and run (as root, on Debian 12).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  liblcm-dev libglib2.0-dev liblcm-bin liblcm-java libjchart2d-java default-jdk-headless
  libeigen3-dev libsundials-dev libspdlog-dev libgtest-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libzstd-dev zlib1g-dev libboost-dev
  coinor-libipopt-dev
  iproute2 procps nftables
  slurm-wlm munge
  python3 python3-numpy python3-pandas default-jre xvfb x11-utils imagemagick
  gnuplot-nox chromium clang-format
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm run the tests that read our files with the formats' official readers (npm
# packages): Debian's, unless a node and npm are on the machine already (a distribution that
# bundles npm with nodejs conflicts with Debian's npm package).
command -v node > /dev/null || missing+=(nodejs)
command -v npm > /dev/null || missing+=(npm)
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}; run this script as root (apt-get needs it)" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"
