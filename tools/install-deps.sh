#!/usr/bin/env bash
# Installs every Debian 12 package sdfc needs to build, test and render.
# Idempotent; skips apt-get when everything is already present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  glslang-dev glslang-tools spirv-tools
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  libglm-dev libfmt-dev libcli11-dev nlohmann-json3-dev libstb-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  libglfw3-dev libimgui-dev
  xvfb xauth
  python3-matplotlib python3-jsonschema
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
