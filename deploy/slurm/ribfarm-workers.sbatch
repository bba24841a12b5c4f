#!/usr/bin/env bash
# Starts one ribfarm worker on each node of a Slurm allocation, connecting out to a
# coordinator that runs elsewhere (a service host), for as long as the allocation lasts:
#   sbatch --nodes=16 deploy/slurm/ribfarm-workers.sbatch
# The coordinator's public key and the workers' key pair are read from a directory shared
# by the nodes (RIBFARM_KEYS, mode 0700, owned by the submitting user). Each worker keeps
# its blob cache on node-local disk. When the allocation ends Slurm sends SIGTERM: the
# workers stop, and the coordinator re-runs the tasks they held elsewhere.
#SBATCH --job-name=ribfarm-workers
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --exclusive
#SBATCH --time=12:00:00
#SBATCH --signal=TERM@60
#SBATCH --output=ribfarm-workers-%j.log
set -euo pipefail

: "${RIBFARM_COORDINATOR:?set RIBFARM_COORDINATOR, e.g. tcp://farm-coordinator:7370}"
keys=${RIBFARM_KEYS:-$HOME/.ribfarm/keys}
bin=${RIBFARM_BIN:-/usr/local/bin}
cache=${RIBFARM_CACHE:-${TMPDIR:-/tmp}/ribfarm-worker-$SLURM_JOB_ID}
cache_mb=${RIBFARM_CACHE_MB:-20480}

for f in "$keys/coordinator.pub" "$keys/worker.key"; do
  [[ -r $f ]] || { echo "ribfarm-workers: $f is missing or unreadable" >&2; exit 2; }
done

# One task per node; each worker uses the cores Slurm gave it and names itself after the node.
srun --kill-on-bad-exit=0 bash -c '
  exec "$0"/ribfarm-worker --coordinator "$1" --coordinator-key "$2/coordinator.pub" --key "$2/worker.key" \
       --cache "$3" --cache-mb "$4" --threads "${SLURM_CPUS_ON_NODE:-0}" --name "$(hostname -s):slurm-$SLURM_JOB_ID"
' "$bin" "$RIBFARM_COORDINATOR" "$keys" "$cache" "$cache_mb"
