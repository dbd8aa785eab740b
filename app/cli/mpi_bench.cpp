#include "app/cli/mpi_bench.h"

#include <time.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>

#include <nlohmann/json.hpp>

#include "app/cli/mpi_option.h"
#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/eval/simulation_benchmark.h"
#include "engine/io/experiment_config.h"
#include "engine/model/urdf_loader.h"
#include "engine/store/run_session.h"

namespace dyret::cli {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Evaluations queued per rank for the zdt1 rounds: the ranks answer faster than rank 0 handles
/// an answer, so answers queue up and rank 0 is the bottleneck, as with many ranks.
constexpr int kSaturatingInFlight = 16;

/// CPU seconds this process has used (all its threads).
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Times one batch through a backend (every outcome waited for).
double timeBatch(EvaluationBackend& backend, const std::vector<EvaluationRequest>& requests) {
  const auto start = std::chrono::steady_clock::now();
  backend.evaluate(requests, [](std::size_t, const EvaluationOutcome&) { return true; });
  return secondsSince(start);
}

}  // namespace

void runMpiBenchmark(int repeats, int evaluations, bool json) {
  MpiOption mpi;
  if (!mpi.startIsRankZero(true)) {
    return;  // an evaluating rank
  }
  const int ranks = mpi.ranks();
  const int workers = ranks - 1;
  const auto say = [](const std::string& line) { std::cerr << "bench: mpi: " << line << "\n"; };

  // 1. The P4 preset's evaluations: one process on one core, then the evaluating ranks.
  const auto preset = resourceDir() / "experiments" / "p4-complexity-0.yaml";
  const std::string text = readWholeFile(preset).value_or("");
  ExperimentConfig p4 = parseExperimentConfig(text, preset.string());
  p4.threads = 1;
  const RobotModel model = loadRobotModel(p4.robot.urdfPath());
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<EvaluationRequest> requests;
  for (int i = 0; i < evaluations; ++i) {
    EvaluationRequest r;
    r.individual_id = i + 1;
    r.noise_seed = random();
    for (int g = 0; g < p4.geneCount(); ++g) {
      r.genes.push_back(unit(random));
    }
    requests.push_back(std::move(r));
  }
  const auto local = makeSimulationBackend(p4, model);
  const auto remote = mpi.factory(text, preset.string())(p4, model);
  // The ranks' start-up: their process start to MPI initialised, then the P4 experiment set up.
  // The part this program decides is everything but OpenMPI's MPI_Init (its wire-up of the job).
  std::vector<double> startup;
  double own_max = 0.0;
  for (const MpiOption::RankStartup& s : mpi.lastSetup()) {
    startup.push_back(s.started_s < 0 ? -1.0 : s.started_s + s.setup_s);
    own_max = std::max(own_max, s.loaded_s + s.setup_s);
    say("rank " + std::to_string(startup.size()) + " start-up: " + formatFixed(s.loaded_s, 3) +
        " s to main, " + formatFixed(s.started_s - s.loaded_s, 3) + " s in MPI_Init, " +
        formatFixed(s.setup_s, 3) + " s to set up P4");
  }
  std::vector<double> efficiency, local_rate, remote_rate;
  for (int r = 0; r < repeats; ++r) {
    // Interleaved, so that both see the machine as it is at that moment.
    const double one = timeBatch(*local, requests);
    const double many = timeBatch(*remote, requests);
    local_rate.push_back(evaluations / one);
    remote_rate.push_back(evaluations / many);
    efficiency.push_back(one / (workers * many));
    say("round " + std::to_string(r + 1) + ": one core " + formatFixed(local_rate.back(), 2) +
        " evaluations/s, " + std::to_string(workers) + " ranks " +
        formatFixed(remote_rate.back(), 2) + " evaluations/s: efficiency " +
        formatFixed(100 * efficiency.back(), 1) + " %");
  }

  // 2. Rank 0's own cost: a zero-cost problem through the MPI backend into a run file.
  const std::string zdt_text =
      "format: dyret-experiment/1\nproblem: zdt1\npopulation: 100\ngenerations: 20\nseed: 3\n";
  const ExperimentConfig zdt = parseExperimentConfig(zdt_text, "bench zdt1");
  const auto run_path = std::filesystem::temp_directory_path() /
                        ("dyret-bench-mpi-" + std::to_string(getpid()) + ".db");
  // The ranks answer zdt1 faster than rank 0 handles an answer (16 queued per rank), so rank 0
  // is the bottleneck, as with many ranks: its wall time per evaluation is its cost (the
  // conservative figure: it includes waits and sharing a core), its CPU time the lower bound.
  std::vector<double> per_evaluation, cpu_per_evaluation;
  for (int r = 0; r < repeats; ++r) {
    std::filesystem::remove(run_path);
    auto session = startRun(run_path, zdt, zdt_text, true,
                            mpi.factory(zdt_text, "bench zdt1", kSaturatingInFlight));
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = processCpuSeconds();
    session->run->run();
    const double cpu = processCpuSeconds() - cpu_start;
    const double wall = secondsSince(start);
    per_evaluation.push_back(wall / (zdt.population * zdt.generations));
    cpu_per_evaluation.push_back(cpu / (zdt.population * zdt.generations));
    say("zdt1 round " + std::to_string(r + 1) + ": " + formatFixed(1e6 * per_evaluation.back(), 1) +
        " us wall, " + formatFixed(1e6 * cpu_per_evaluation.back(), 1) +
        " us CPU per evaluation on rank 0");
  }
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(run_path.string() + suffix);
  }
  const double eff_min = *std::min_element(efficiency.begin(), efficiency.end());
  const double cost_median = median(per_evaluation);
  const double cost_min = *std::min_element(per_evaluation.begin(), per_evaluation.end());
  const double cpu_median = median(cpu_per_evaluation);
  const double cpu_min = *std::min_element(cpu_per_evaluation.begin(), cpu_per_evaluation.end());
  // A dyret evaluation on one core takes 1 / rate; rank 0 spends cost_median on each.
  const double busy_ranks = (1.0 / median(local_rate)) / cost_median;
  const double startup_max =
      startup.empty() ? 0.0 : *std::max_element(startup.begin(), startup.end());
  if (json) {
    nlohmann::ordered_json j;
    j["ranks"] = ranks;
    j["evaluating_ranks"] = workers;
    j["evaluations_per_round"] = evaluations;
    j["one_core_evaluations_per_s"] = local_rate;
    j["mpi_evaluations_per_s"] = remote_rate;
    j["parallel_efficiency"] = efficiency;
    j["parallel_efficiency_median"] = median(efficiency);
    j["rank0_s_per_evaluation"] = per_evaluation;
    j["rank0_s_per_evaluation_median"] = cost_median;
    j["rank0_cpu_s_per_evaluation"] = cpu_per_evaluation;
    j["rank0_cpu_s_per_evaluation_median"] = cpu_median;
    j["rank_startup_s"] = startup;
    j["rank_startup_s_max"] = startup_max;
    j["rank_startup_without_mpi_init_s_max"] = own_max;
    j["ranks_one_rank0_keeps_busy"] = busy_ranks;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("MPI: %d ranks (rank 0 keeps the run, %d evaluate), %d rounds, min / median\n", ranks,
              workers, repeats);
  std::printf("P4 evaluations/s, one core        %s / %s\n",
              formatFixed(*std::min_element(local_rate.begin(), local_rate.end()), 2).c_str(),
              formatFixed(median(local_rate), 2).c_str());
  std::printf("P4 evaluations/s, %d ranks         %s / %s\n", workers,
              formatFixed(*std::min_element(remote_rate.begin(), remote_rate.end()), 2).c_str(),
              formatFixed(median(remote_rate), 2).c_str());
  std::printf("parallel efficiency               %s / %s %% of %dx one core (target >= 90 %%)\n",
              formatFixed(100 * eff_min, 1).c_str(),
              formatFixed(100 * median(efficiency), 1).c_str(), workers);
  std::printf("rank 0 per evaluation (zdt1)      %s / %s us wall (answers queued: rank 0 the bottleneck)\n",
              formatFixed(1e6 * cost_min, 1).c_str(), formatFixed(1e6 * cost_median, 1).c_str());
  std::printf("rank 0 CPU per evaluation (zdt1)  %s / %s us (messages, NSGA-II, run store)\n",
              formatFixed(1e6 * cpu_min, 1).c_str(), formatFixed(1e6 * cpu_median, 1).c_str());
  std::printf("start-up per rank                 %s s at most, %s s without MPI_Init (target < 0.2 s)\n",
              formatFixed(startup_max, 3).c_str(), formatFixed(own_max, 3).c_str());
  std::printf("ranks one rank 0 keeps busy       %s at P4 speed (target >= 1000)\n",
              formatFixed(busy_ranks, 0).c_str());
}

}  // namespace dyret::cli
