#!/usr/bin/env bash
# ctest (dsn~sweep-runs~1): a sweep as a 4-task Slurm array on a single-node cluster started on
# localhost, merged, must be the same bytes as the local run. Needs root and Debian's slurm-wlm
# and munge (.ci/install-packages). Usage: sweep_on_slurm.sh ANDI SWEEP_FILE WORKDIR SOURCE_DIR
set -euo pipefail
andi=$1 sweep=$2 work=$3 source=$4
rm -rf "${work}"
mkdir -p "${work}/out"
cluster=${source}/tests/slurm/local_cluster.sh
trap 'bash "${cluster}" stop "${work}/cluster"' EXIT
start=$SECONDS
export "$(bash "${cluster}" start "${work}/cluster" | tail -1)"
echo "cluster up in $((SECONDS - start)) s (SLURM_CONF=${SLURM_CONF})"
"${andi}" sweep run "${sweep}" --out "${work}/local" --threads 2 > /dev/null
start=$SECONDS
(cd "${work}" && sbatch --wait --array=0-3 --output="${work}/task-%a.log" \
  "${source}/src/cli/andi-sweep.sbatch" "${andi}" "${sweep}" "${work}/out/sweep")
echo "4-task array done in $((SECONDS - start)) s"
"${andi}" sweep merge "${work}"/out/sweep.shard-{0,1,2,3} --out "${work}/merged"
for ext in csv jsonl; do
  if ! cmp "${work}/local.${ext}" "${work}/merged.${ext}"; then
    echo "sweep_on_slurm: the merged ${ext} differs from the local run" >&2
    exit 1
  fi
done
echo "the 4 array tasks merged are the same bytes as the local run ($(($(wc -l < "${work}/local.csv") - 1)) cases)"
