#!/usr/bin/env bash
# Installs every Debian 12 package sdfc needs to build, test and render, at
# the versions a fresh install gets today.
#
# Missing packages are installed. Under CI=true (or SDFC_UPGRADE_PACKAGES=1)
# the package lists are refreshed and every listed package that has a newer
# version is upgraded too, so a machine that has been used before tests what a
# new machine tests (issue 25: a new Mesa leaked where an old one did not).
# Otherwise, a listed package with a newer version in the local lists gets a
# warning. Then prints the versions the build and tests will use.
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
  ffmpeg  # sdfr --animate -o clip.mp4 / clip.gif
  clang libclang-rt-14-dev
)

installed_version() { dpkg-query -W -f='${Status} ${Version}' "$1" 2>/dev/null | sed -n 's/^install ok installed //p'; }
# "package installed candidate" for each listed package that has a newer
# candidate in the local package lists (one dpkg-query and one apt-cache call).
stale_packages() {
  join <(dpkg-query -W -f='${Package} ${Status} ${Version}\n' "${packages[@]}" 2>/dev/null |
           awk '$4 == "installed" { print $1, $5 }' | sort) \
       <(apt-cache policy "${packages[@]}" 2>/dev/null |
           awk '/^[^ ].*:$/ { sub(":$", ""); name = $1 } /^ *Candidate:/ { print name, $2 }' | sort) |
    awk '$3 != "(none)" && $2 != $3'
}

missing=()
for p in "${packages[@]}"; do
  [ -n "$(installed_version "$p")" ] || missing+=("$p")
done

upgrade=0
if [ "${CI:-}" = true ] || [ "${SDFC_UPGRADE_PACKAGES:-0}" = 1 ]; then upgrade=1; fi

sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -gt 0 ] || [ $upgrade = 1 ]; then
  if ! $sudo_cmd apt-get update -qq; then
    [ ${#missing[@]} -gt 0 ] && { echo "install-deps: apt-get update failed and ${missing[*]} are missing" >&2; exit 1; }
    echo "install-deps: warning: could not refresh the package lists; testing the installed versions" >&2
  fi
fi

if [ $upgrade = 1 ]; then
  stale=$(stale_packages | awk '{ print $1 }' | xargs)
  [ -n "$stale" ] && echo "install-deps: upgrading $stale"
  # apt-get install brings each listed package to its candidate version, and
  # the libraries they pin (libvulkan1, Mesa's libraries) along with them.
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${packages[@]}"
elif [ ${#missing[@]} -gt 0 ]; then
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  stale_packages | while read -r p have want; do
    echo "install-deps: warning: $p $have is installed, $want is available;" \
         "a new machine tests with $want (SDFC_UPGRADE_PACKAGES=1 upgrades; CI always does)" >&2
  done
fi

# What the build and the tests run on, so a log says which driver it was.
echo "== toolchain and Vulkan stack (Debian package versions)"
for p in mesa-vulkan-drivers libvulkan1 vulkan-validationlayers glslang-dev spirv-tools libllvm15 \
         cmake ninja-build g++ clang; do
  printf '  %-24s %s\n' "$p" "$(installed_version "$p" || true)"
done
