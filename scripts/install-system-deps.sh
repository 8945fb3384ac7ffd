#!/usr/bin/env bash
# Installs the system libraries manikin builds against, from Debian's packages:
#   libeigen3-dev (Eigen 3.4), libnlopt-cxx-dev (NLopt 2.7, C++ API), and for the C++ test suite,
#   benchmarks and fuzzing libgtest-dev, libbenchmark-dev, clang and libclang-rt-dev (libFuzzer); cmake,
#   ninja and a C++17 compiler must be present (pip supplies cmake and ninja to the Python build itself).
# Needs root (or sudo). Safe to run again: packages already installed are skipped.
set -euo pipefail

packages=(libeigen3-dev libnlopt-cxx-dev libgtest-dev libbenchmark-dev clang libclang-rt-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-system-deps: all present (${packages[*]})"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo=""
elif command -v sudo >/dev/null 2>&1; then
  sudo="sudo"
else
  cat >&2 <<MSG
install-system-deps: missing ${missing[*]}, and this needs root.
Ask an administrator to run:  apt-get install -y ${missing[*]}
or point CMake at your own builds of Eigen >= 3.3 and NLopt >= 2.6 with
  CMAKE_PREFIX_PATH=/path/to/prefix pip install .
MSG
  exit 1
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "install-system-deps: no apt-get here; install Eigen 3 and NLopt (with its C++ header) yourself" >&2
  exit 1
fi
echo "install-system-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" g++ >/dev/null
echo "install-system-deps: done"
