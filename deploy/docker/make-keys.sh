#!/usr/bin/env bash
# Writes the CURVE keys compose.yaml mounts: coordinator, worker and client pairs, and the
# authorised directory holding the worker's and client's public keys.
#   deploy/docker/make-keys.sh DIR [RIBFARM_BINARY]
# The secret files are made readable by the image's ribfarm user (uid of the container) by
# mode 0600 and ownership 7370 (the uid the Dockerfile gives that user).
set -euo pipefail
dir=${1:?usage: make-keys.sh DIR [ribfarm]}
ribfarm=${2:-ribfarm}
mkdir -p "$dir/authorized"
for role in coordinator worker client; do
  [[ -e $dir/$role.key ]] || "$ribfarm" keygen -o "$dir/$role"
done
cp "$dir/worker.pub" "$dir/client.pub" "$dir/authorized/"
chown 7370:7370 "$dir"/*.key 2>/dev/null || echo "make-keys: chown 7370 failed; the container user must be able to read the .key files"
