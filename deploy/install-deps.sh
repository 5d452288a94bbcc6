#!/usr/bin/env bash
# Installs everything stereomocap needs to build, run and test on Debian 12. Idempotent: packages that are
# already present are skipped, so running it on every build costs a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libopencv-dev libboost-dev libboost-system-dev nlohmann-json3-dev libeigen3-dev
  libsqlite3-dev libusb-1.0-0-dev libuvc-dev libcli11-dev libspdlog-dev libfmt-dev libturbojpeg0-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  clang-format chromium ccache opencv-doc
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

# Node.js may come from elsewhere than Debian (its npm then ships inside the nodejs package): ask for the
# commands, not for Debian's package names.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all Debian packages present"
fi
