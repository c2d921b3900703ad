#!/usr/bin/env bash
# Installs, from Debian 12's packages, exactly what dmls-study needs to build, test and draw its
# reports. Does nothing when everything is already installed. Run as root or with sudo.
set -euo pipefail

packages=(
  g++ make cmake ninja-build pkg-config git  # toolchain
  libeigen3-dev                          # linear algebra
  libnlopt-dev libnlopt-cxx-dev          # optimisation
  libhdf5-dev hdf5-tools                 # result store (h5dump to inspect it)
  libgsl-dev                             # RNG, quasi-random sequences, statistics
  libtomlplusplus-dev                    # input files
  libudunits2-dev libudunits2-data       # units of input quantities
  libcli11-dev                           # command line
  libfmt-dev libspdlog-dev               # text and logs
  nlohmann-json3-dev                     # summary.json, surrogate.json
  libgtest-dev libgmock-dev              # tests
  libbenchmark-dev                       # benchmarks
  gnuplot-nox                            # plots (pngcairo and svg terminals)
  libxml2-utils                          # xmllint: the tests parse the ParaView files
  openmpi-bin libopenmpi-dev             # campaigns over MPI ranks (optional to build)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
