#!/usr/bin/env bash
# Installs the Debian packages glint needs to build, test and compare against Mesa.
# Idempotent: installs only what is missing, so repeated `make` calls cost one dpkg query.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libpng-dev libstb-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev
  mesa-common-dev libosmesa6 libosmesa6-dev libglu1-mesa libglu1-mesa-dev
  libsdl2-dev xvfb xdotool x11-apps
  clang libclang-rt-14-dev ccache
  glslang-dev spirv-tools spirv-headers
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
