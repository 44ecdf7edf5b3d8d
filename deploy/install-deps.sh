#!/usr/bin/env bash
# Installs every build and run dependency of Shoal from Debian 12 packages.
# Idempotent: packages already present are skipped, and apt is not touched
# at all when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config git
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcpp-httplib-dev
  default-jre-headless
  # tests/hosts: namespaces and a bridge (ip), and the wire capture; tshark's
  # wireshark-common asks about non-root capture, answered "no" by
  # DEBIAN_FRONTEND=noninteractive below (the test captures as root).
  iproute2
  tshark
  nftables  # tests/hosts: a lossy LAN drops UDP with an nft numgen rule (netem is not here)
  # tests/interop: a Cyclone DDS reader of a run (a second DDS implementation)
  cyclonedds-dev cyclonedds-tools
  strace dpkg-dev  # tests/install watches the installed programs; cpack -G DEB uses dpkg-shlibdeps
  # tests/containers: the offline image (podman, runc for Debian's podman 4.3,
  # iptables for netavark, policy.json) and both compose tools
  podman runc iptables golang-github-containers-common mmdebstrap
  podman-compose docker-compose
  # shoal keys and tests/interop/make_stranger_keys.sh: DDS-Security keystores are
  # made with the openssl command-line tool
  openssl
  # tests/fuzz: libFuzzer and clang's sanitizer runtimes (build-fuzz), ccache for its builds
  clang-14 libclang-rt-14-dev ccache
  # make lint: the format check, clang-tidy (run-clang-tidy), the docs check (python3)
  clang-format clang-tidy python3
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
