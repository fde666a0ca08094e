#!/usr/bin/env bash
# Runs the README's test command on a bare Debian 12, the promise README.md
# makes: a debootstrap --variant=minbase root, the project cloned into it with
# ../shared beside it, scripts/test.sh as root in a chroot with a clean
# environment, so only Debian's own packages (nodejs 18 included) are used.
#   sudo scripts/fresh_debian_check.sh [--root /srv/bookworm] [--branch BRANCH] [--shared DIR]
# A proxy CA that the host trusts (NODE_EXTRA_CA_CERTS or the system bundle)
# is copied in and handed to node the same way, or npm fails on the TLS chain.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
root=/srv/bookworm
branch=$(git -C "$here" rev-parse --abbrev-ref HEAD)
shared=$(cd "$here/.." && pwd)/shared
while [ $# -gt 0 ]; do
  case "$1" in
    --root) root=$2; shift 2 ;;
    --branch) branch=$2; shift 2 ;;
    --shared) shared=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
log() { printf '[fresh-debian] %s\n' "$*"; }

if [ ! -x "$root/usr/bin/apt-get" ]; then
  command -v debootstrap >/dev/null || apt-get install -y -q debootstrap
  log "debootstrap --variant=minbase bookworm $root"
  debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian
fi
# What a Debian 12 installation has in its sources: main, updates, security.
cat > "$root/etc/apt/sources.list" <<SRC
deb http://deb.debian.org/debian bookworm main
deb http://deb.debian.org/debian bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
SRC
cp /etc/resolv.conf "$root/etc/resolv.conf"
for f in /etc/apt/apt.conf.d/*; do
  grep -qi -E 'proxy|Check-Valid|Check-Date' "$f" 2>/dev/null && cp "$f" "$root/etc/apt/apt.conf.d/"
done
ca=${NODE_EXTRA_CA_CERTS:-/etc/ssl/certs/ca-certificates.crt}
# Outside /etc/ssl: Debian's ca-certificates package rewrites that bundle.
cp "$ca" "$root/usr/local/share/host-ca.crt"

rm -rf "$root/root/splinelab" "$root/root/shared"
git clone -q --branch "$branch" "$here" "$root/root/splinelab"
cp -r "$shared" "$root/root/shared"

mounted=()
for m in proc sys dev dev/pts dev/shm; do
  if ! mountpoint -q "$root/$m"; then
    case $m in
      proc) mount -t proc proc "$root/proc" ;;
      sys) mount -t sysfs sys "$root/sys" ;;
      dev) mount --bind /dev "$root/dev" ;;
      dev/pts) mount -t devpts devpts "$root/dev/pts" ;;
      dev/shm) mount -t tmpfs -o size=2g tmpfs "$root/dev/shm" ;;
    esac
    mounted=("$root/$m" "${mounted[@]}")
  fi
done
cleanup() { for m in "${mounted[@]}"; do umount -l "$m" || true; done; }
trap cleanup EXIT

log "scripts/test.sh in the chroot (branch $branch)"
start=$(date +%s)
set +e
chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  NODE_EXTRA_CA_CERTS=/usr/local/share/host-ca.crt npm_config_cafile=/usr/local/share/host-ca.crt \
  DEBIAN_FRONTEND=noninteractive \
  bash -c 'cd /root/splinelab && node --version 2>/dev/null; bash scripts/test.sh; rc=$?; node --version; exit $rc'
rc=$?
set -e
log "scripts/test.sh exited $rc after $(( $(date +%s) - start )) s"
exit $rc
