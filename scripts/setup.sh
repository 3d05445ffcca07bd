#!/usr/bin/env bash
# Installs what Quad_mesh_processing needs on Debian 12 when it is missing
# (only when run as root; otherwise it says what to install), then exports
# QMP_JOBS and QMP_CMAKE_LAUNCHER for the build scripts. Sourced by demo.sh and test.sh.
set -euo pipefail

QMP_PACKAGES=(cmake g++ make libcgal-dev libcgal-demo libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libtbb-dev ccache)

qmp_missing=()
for p in "${QMP_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || qmp_missing+=("$p")
done
if [ ${#qmp_missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null; then
    echo "setup: installing ${qmp_missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >&2
    apt-get install -y -q --no-install-recommends "${qmp_missing[@]}" >&2
  else
    echo "setup: missing Debian packages: ${qmp_missing[*]} (run as root to install them)" >&2
    exit 1
  fi
fi

QMP_JOBS=${QMP_JOBS:-2}
QMP_CMAKE_LAUNCHER=()
if command -v ccache >/dev/null; then
  QMP_CMAKE_LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  ccache --max-size=5G >/dev/null 2>&1 || true
fi
export QMP_JOBS
