#!/usr/bin/env bash
# Installs the Debian packages in scripts/deps.txt that are missing. Idempotent; silent when all are present.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mapfile -t wanted < <(grep -vE '^\s*(#|$)' "$here/deps.txt")
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then "$here/setup_pose.sh"; exit 0; fi
echo "setup: installing ${#missing[@]} Debian package(s): ${missing[*]}"
sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
# Pose models and the tfjs peer (npm; warns instead of failing when npm is unreachable).
"$here/setup_pose.sh"
