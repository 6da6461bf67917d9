#!/usr/bin/env bash
# Installs the Debian packages blocksim needs, and only those that are missing.
# Silent when everything is present; as root it installs with apt-get, otherwise it says what to run.
set -euo pipefail
# python3-numpy and python3-scipy: the reference the discrete LTI blocks' test compares with (scipy.signal).
# pybind11-dev, python3-dev, python3-pytest, python3-matplotlib: the Python module (python/), its tests and
# its examples, for Debian's /usr/bin/python3.
# libhdf5-dev, libmatio-dev, zlib1g-dev: the h5 and mat scope logs (zlib: MAT v5's compression); python3-h5py
# (and scipy.io) read them back in the tests.
# libjs-dygraphs: the charting library `blocksim inspect` compiles into its page; chromium, chromium-driver and
# python3-selenium: the page's browser test (tests/inspect/browser_test.py); libcpp-httplib-dev: `inspect --serve`.
packages=(cmake ninja-build ccache g++ clang libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
          libcli11-dev libmuparser-dev gnuplot-nox graphviz libopenmpi-dev openmpi-bin libsundials-dev libfftw3-dev
          python3-numpy python3-scipy pybind11-dev python3-dev python3-pytest python3-matplotlib
          libhdf5-dev libmatio-dev zlib1g-dev python3-h5py
          libjs-dygraphs chromium chromium-driver python3-selenium libcpp-httplib-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "blocksim needs these Debian packages: ${missing[*]}" >&2
  echo "Install them with:  sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
echo "Installing missing Debian packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >/dev/null
apt-get install -y -qq "${missing[@]}" >/dev/null
