#!/usr/bin/env bash
# Makes this Debian 12 machine able to run deploy/docker-compose.yml with Podman, for the
# compose smoke test (tests/compose/) and for users without Docker. Safe to run again.
#  - installs podman, podman-compose, runc and debootstrap if missing;
#  - sets runc as the runtime and container ulimits this machine allows, in
#    /etc/containers/containers.conf, unless that file exists already (crun fails on
#    cgroup v1 hybrid hosts; containers may not raise resource limits here);
#  - makes the debian:bookworm base image from the Debian mirror apt uses when no image
#    registry is reachable (debootstrap; the root file system is cached in
#    /var/cache/viewplan, so a second run takes seconds).
set -euo pipefail
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

packages=(podman podman-compose runc debootstrap uidmap slirp4netns fuse-overlayfs)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "prepare-podman: installing ${missing[*]}"
  $sudo apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi

conf=/etc/containers/containers.conf
if [ ! -e "$conf" ]; then
  echo "prepare-podman: writing $conf (runtime runc, ulimits 1024)"
  $sudo mkdir -p /etc/containers
  printf '[containers]\ndefault_ulimits = ["nofile=1024:1024", "nproc=1024:1024"]\n[engine]\nruntime = "runc"\n' |
    $sudo tee "$conf" >/dev/null
fi

image=docker.io/library/debian:bookworm
if podman image exists "$image"; then
  echo "prepare-podman: $image present"
  exit 0
fi
cache=/var/cache/viewplan
tarball=$cache/debian-bookworm-rootfs.tar
if [ ! -s "$tarball" ]; then
  mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  mirror=${mirror:-http://deb.debian.org/debian}
  echo "prepare-podman: debootstrap bookworm from $mirror"
  $sudo mkdir -p "$cache"
  rootfs=$(mktemp -d)
  $sudo debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >/dev/null
  $sudo tar -C "$rootfs" -cf "$tarball.partial" .
  $sudo mv "$tarball.partial" "$tarball"
  $sudo rm -rf "$rootfs"
fi
podman import "$tarball" "$image" >/dev/null
echo "prepare-podman: $image imported"
