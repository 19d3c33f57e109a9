#!/usr/bin/env bash
# Installs the Debian 12 packages tpn needs that are not installed yet; does nothing when all are.
# Used by `make run`, `make test` and `make bench`; `make fuzz` calls it as `install_deps.sh fuzz`,
# which adds clang and its libFuzzer runtime, and `make test-tsan` as `install_deps.sh tsan`, which
# adds what tools/build_tsan_onetbb.sh needs to fetch and unpack oneTBB's source. Needs root (or
# sudo) only when something is missing.
set -euo pipefail

packages=(
  cmake make g++ pkg-config
  libeigen3-dev libtbb-dev libceres-dev coinor-libipopt-dev
  libfmt-dev libspdlog-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libsndfile1-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libspectra-dev libpagmo-dev libopenmpi-dev openmpi-bin
  # tests/browser renders report.html in headless Chromium and decodes its PNG screenshots
  chromium zlib1g-dev
)
case "${1:-}" in
  fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
  tsan) packages+=(curl xz-utils) ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "tpn: installing missing Debian packages: ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "tpn: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
