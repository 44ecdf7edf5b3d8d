#!/usr/bin/env bash
# Builds the offline Shoal image from a build folder, without a registry:
#   1. a Debian root filesystem made by mmdebstrap from the host's apt sources
#      with runtime-packages in it, imported as localhost/shoal-base:<key>;
#   2. Shoal's installed tree (cmake --install of BUILD_DIR into a staging
#      folder) copied on top by Containerfile.offline: localhost/shoal:<key>.
# Both are cached in podman's image store, keyed on the content of what goes
# in (the package list and apt sources; the installed tree), so a second run
# with the same binaries builds nothing. Prints the image name on stdout.
#
#   deploy/containers/build-image.sh BUILD_DIR
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=${1:?usage: build-image.sh BUILD_DIR}
[ -f "$build/CMakeCache.txt" ] || {
  echo "build-image.sh: $build is not a CMake build folder (no CMakeCache.txt)" >&2
  exit 2
}
log() { echo "build-image.sh: $*" >&2; }
runtime=(--runtime runc)  # crun fails on hybrid cgroup hosts with Debian's podman 4.3

# The apt sources the host uses (mmdebstrap takes each file as a mirror).
sources=()
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
  [ -s "$f" ] && grep -qE '^[[:space:]]*(deb[[:space:]]|Types:.*deb)' "$f" && sources+=("$f")
done
[ ${#sources[@]} -gt 0 ] || {
  echo "build-image.sh: no apt sources in /etc/apt; expected a Debian mirror to bootstrap from" >&2
  exit 2
}
mapfile -t packages < <(grep -vE '^[[:space:]]*(#|$)' "$here/runtime-packages")

base_key=$(cat "$here/runtime-packages" "${sources[@]}" | sha256sum | cut -c1-16)
base=localhost/shoal-base:$base_key
if podman image exists "$base"; then
  log "base $base cached"
else
  log "base $base: mmdebstrap bookworm with ${packages[*]}"
  include=$(IFS=,; echo "${packages[*]}")
  # The tar goes straight to podman: no root filesystem is left on disk.
  mmdebstrap --quiet --variant=apt --include="$include" \
    --dpkgopt='path-exclude=/usr/share/doc/*' --dpkgopt='path-exclude=/usr/share/man/*' \
    --customize-hook='rm -rf "$1"/var/lib/apt/lists/* "$1"/var/cache/apt/*' \
    --format=tar bookworm - "${sources[@]}" |
    podman import --quiet - "$base" >/dev/null
fi

stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
# --strip: the debug info of a RelWithDebInfo build is most of its size.
DESTDIR=$stage cmake --install "$build" --prefix /usr --strip >/dev/null
[ -x "$stage/usr/bin/shoal-agent" ] || {
  echo "build-image.sh: cmake --install $build installed no usr/bin/shoal-agent; expected" \
    "the installed tree (bin/shoal*, share/shoal)" >&2
  exit 2
}
# The tree's content, not its timestamps: a rebuild with the same output hits.
tree_key=$( (cd "$stage" && find . -type f -print0 | sort -z | xargs -0 sha256sum;
             echo "$base_key"; cat "$here/Containerfile.offline") | sha256sum | cut -c1-16)
image=localhost/shoal:$tree_key
if podman image exists "$image"; then
  log "image $image cached"
else
  log "image $image: installed tree on $base"
  podman build --quiet "${runtime[@]}" --pull=never --build-arg BASE="$base" \
    --label org.shoal.image=tree -f "$here/Containerfile.offline" -t "$image" "$stage" >/dev/null
  podman tag "$image" localhost/shoal:latest
  # Earlier trees' images are superseded: keep the store from growing per build.
  podman images --filter label=org.shoal.image=tree --format '{{.Repository}}:{{.Tag}}' |
    grep -vxF -e "$image" -e localhost/shoal:latest | xargs -r podman rmi --ignore >/dev/null 2>&1 || true
fi
echo "$image"
