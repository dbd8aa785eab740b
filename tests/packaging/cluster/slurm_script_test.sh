#!/bin/bash
# The Slurm script without Slurm: a real mpirun runs the campaign; a stand-in sbatch records the
# resubmission. Usage: slurm_script_test.sh SCRIPT DYRET_CLI MPIEXEC
set -euo pipefail
script=$1
cli=$2
mpiexec=$3
dir=$(mktemp -d)
trap 'rm -rf "${dir}"' EXIT

cat >"${dir}/base.yaml" <<'YAML'
format: dyret-experiment/1
problem: zdt1
population: 8
generations: 3
seed: 1
YAML
cat >"${dir}/sweep.yaml" <<'YAML'
format: dyret-campaign/1
base: base.yaml
grid:
  seed: [1, 2, 3]
YAML
cat >"${dir}/sbatch" <<EOF2
#!/bin/bash
echo "\$@" >>"${dir}/submitted"
EOF2
chmod +x "${dir}/sbatch"

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export CAMPAIGN="${dir}/sweep.yaml" OUT="${dir}/out" DYRET_CLI="${cli}" SBATCH="${dir}/sbatch"
export MPIRUN="${mpiexec} --oversubscribe --mca pml ob1 --mca btl self,vader --mca btl_vader_single_copy_mechanism none"
export SLURM_NTASKS=3

fail() { echo "FAIL: $*" >&2; exit 1; }

# A whole campaign in one job: no resubmission.
bash "${script}" >"${dir}/log1" 2>&1 || { cat "${dir}/log1"; fail "the first job failed"; }
grep -q "3 of 3 runs finished" "${dir}/log1" || { cat "${dir}/log1"; fail "not all runs finished"; }
[ ! -e "${dir}/submitted" ] || fail "resubmitted a finished campaign"

# A run not done yet (its file removed): this job does it, and no resubmission either.
rm "${dir}/out/runs/seed-2.db"
bash "${script}" >"${dir}/log2" 2>&1 || { cat "${dir}/log2"; fail "the second job failed"; }
grep -q "3 of 3 runs finished" "${dir}/log2" || fail "the missing run was not made again"

# A job that leaves runs unfinished (a stand-in mpirun that does nothing) submits the next one.
rm "${dir}/out/runs/seed-3.db"
MPIRUN=true SUBMISSION=4 bash "${script}" >"${dir}/log3" 2>&1 || true
grep -q "2 of 3 runs finished" "${dir}/log3" || { cat "${dir}/log3"; fail "status not read"; }
grep -q -- "--export=ALL,SUBMISSION=5" "${dir}/submitted" || fail "not resubmitted"

# The last allowed submission does not submit again.
rm "${dir}/submitted"
MPIRUN=true SUBMISSION=20 bash "${script}" >"${dir}/log4" 2>&1 && fail "the last job said done"
[ ! -e "${dir}/submitted" ] || fail "resubmitted past MAX_SUBMISSIONS"
echo "ok"
