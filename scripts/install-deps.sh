#!/usr/bin/env bash
# Installs the Debian 12 packages terrace needs, only those that are missing.
# Idempotent: a machine that has everything does nothing and asks no registry.
set -euo pipefail

PKGS=(
  build-essential cmake ninja-build ccache pkg-config git
  clang libclang-rt-14-dev
  libeigen3-dev libode-dev libopencv-dev liburdfdom-dev libceres-dev libsundials-dev
  libosmesa6-dev libgl-dev libyaml-cpp-dev libxxhash-dev libzstd-dev zlib1g-dev libcli11-dev
  libprotobuf-dev protobuf-compiler libgtest-dev
  # terrace falsify: derivative-free global search (DIRECT-L, CRS2) and local refinement (BOBYQA).
  libnlopt-dev
  # Ed25519 signatures over a log's chain, fingerprint and run metadata (terrace sign, keygen).
  libsodium-dev
  nodejs
  # terrace report --pdf prints through headless Chromium; the suite opens a
  # report in it (console errors, a screenshot that is not blank).
  chromium fonts-dejavu-core
  # terrace campaign --slurm submits with sbatch; the suite starts a one-node
  # Slurm (slurmctld + slurmd, munge) to run a campaign through it.
  slurm-client slurmctld slurmd munge
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# npm ships inside NodeSource's nodejs but is a separate package for Debian's
# own nodejs (which conflicts with the NodeSource build): ask only when absent.
if ! command -v npm >/dev/null 2>&1; then
  missing+=(npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
