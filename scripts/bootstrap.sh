#!/usr/bin/env bash
# Installs, from Debian 12's packages (and, for the browser test, puppeteer-core from npm), whatever
# hexswarm needs to build and test that this machine lacks. Safe to run again: packages already present
# are skipped without touching apt.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libabsl-dev libboost-dev libbox2d-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libpugixml-dev zlib1g-dev libcpp-httplib-dev libssl-dev
  libosmesa6-dev libstb-dev libpng-dev
  clang libclang-rt-14-dev
  libgtest-dev libbenchmark-dev
  parallel
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-matplotlib python3-distributed
  chromium nodejs
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"
fi
# The viewer's browser test drives Chromium with puppeteer-core, from npm, pinned by the lock file.
here=$(cd "$(dirname "$0")/.." && pwd)
if [ ! -d "$here/tests/browser/node_modules/puppeteer-core" ]; then
  echo "bootstrap: npm ci in tests/browser (puppeteer-core)" >&2
  npm ci --prefix "$here/tests/browser" --no-audit --no-fund --loglevel=error
fi
