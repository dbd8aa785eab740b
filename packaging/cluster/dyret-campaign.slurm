#!/bin/bash
# A DyRET campaign on a Slurm cluster: one mpirun per allocation (rank 0 keeps the run files,
# every other rank evaluates), resubmitted until every run of the campaign is finished. Each
# submission resumes where the last one stopped; a job killed by its time limit loses only the
# evaluations in flight.
#
#   sbatch --export=ALL,CAMPAIGN=$PWD/p4.yaml,OUT=$PWD/p4-out dyret-campaign.slurm
#
# CAMPAIGN    the campaign file (format: dyret-campaign/1), on storage every node sees
# OUT         the campaign folder (made by the first job), on shared storage
# DYRET_CLI   the dyret-cli to run (default: dyret-cli on PATH)
# MPIRUN      the launcher (default: mpirun; srun --mpi=pmix works too)
# MAX_SUBMISSIONS  how many jobs at most, this one included (default 20)
#
#SBATCH --job-name=dyret-campaign
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=%x-%j.log
set -euo pipefail

: "${CAMPAIGN:?set CAMPAIGN to the campaign file}"
: "${OUT:?set OUT to the campaign folder}"
DYRET_CLI=${DYRET_CLI:-dyret-cli}
MPIRUN=${MPIRUN:-mpirun}
SBATCH=${SBATCH:-sbatch}
MAX_SUBMISSIONS=${MAX_SUBMISSIONS:-20}
SUBMISSION=${SUBMISSION:-1}
RANKS=${SLURM_NTASKS:-2}

echo "dyret-campaign: submission ${SUBMISSION} of at most ${MAX_SUBMISSIONS}, ${RANKS} ranks"
# A failed run (a damaged file) or a stopped job ends mpirun with an error; what is done stays.
status=0
${MPIRUN} -np "${RANKS}" "${DYRET_CLI}" campaign "${CAMPAIGN}" --out "${OUT}" --mpi || status=$?

report=$("${DYRET_CLI}" campaign status "${OUT}" --json)
planned=$(grep -c '"name":' <<<"${report}" || true)
finished=$(grep -c '"state": "finished"' <<<"${report}" || true)
echo "dyret-campaign: ${finished} of ${planned} runs finished (mpirun said ${status})"
if [ "${finished}" -eq "${planned}" ]; then
  exit 0
fi
if grep -q '"state": "unreadable"' <<<"${report}"; then
  echo "dyret-campaign: a run file is unreadable (campaign status ${OUT}); not resubmitting" >&2
  exit 2
fi
if [ "${SUBMISSION}" -ge "${MAX_SUBMISSIONS}" ]; then
  echo "dyret-campaign: ${MAX_SUBMISSIONS} submissions made; not resubmitting" >&2
  exit 1
fi
"${SBATCH}" --export=ALL,SUBMISSION=$((SUBMISSION + 1)) "$0"
