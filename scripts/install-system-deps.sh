#!/usr/bin/env bash
# Installs, from Debian's packages, what the README's commands need beyond a stock Debian:
#   python3-venv, python3-dev, g++   the virtual environment, the Python headers and the C++17 compiler
#   libeigen3-dev, libnlopt-cxx-dev  Eigen 3.4 and NLopt (C++ API); optional for the Python package (without
#                                    them its build takes Eigen from PyPI's cmeel-eigen and compiles the NLopt
#                                    shipped in third_party/), used when present
#   libgtest-dev, libbenchmark-dev, clang, libclang-rt-dev
#                                    the C++ test suite, benchmarks and fuzzing (libFuzzer)
# pip supplies cmake and ninja to the Python build itself, and the test extras bring auditwheel and patchelf
# (Debian 12's patchelf 0.14.3 is older than auditwheel's minimum, 0.14.5).
# Needs root (or sudo). Safe to run again: packages already installed are skipped. Without root: see the
# message printed below, or README.md ("Other systems") for Homebrew and conda-forge.
set -euo pipefail

packages=(python3-venv python3-dev g++ libeigen3-dev libnlopt-cxx-dev libgtest-dev libbenchmark-dev clang
          libclang-rt-dev)
if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  cat >&2 <<MSG
install-system-deps: this is not a Debian-like system (no dpkg/apt-get). Install a C++17 compiler and Python's
venv and headers yourself; Eigen and NLopt are optional (the build supplies them). README.md, "Other systems",
gives the Homebrew and conda-forge commands.
MSG
  exit 1
fi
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
Only python3-venv, python3-dev and g++ are needed to install and use the Python package: its build takes
Eigen from PyPI (cmeel-eigen) and compiles the NLopt shipped in third_party/ when they are not installed.
MSG
  exit 1
fi
echo "install-system-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-system-deps: done"
