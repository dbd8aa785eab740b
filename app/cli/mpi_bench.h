#pragma once

namespace dyret::cli {

/// `bench --mpi` (under mpirun -np N, N >= 2): on rank 0, the parallel efficiency of the
/// evaluating ranks against one process on one core (the same P4 evaluations, timed in the same
/// run), and rank 0's own cost per evaluation (messages and run store) with a zero-cost problem
/// (zdt1), from which the number of evaluating ranks one rank 0 can keep busy; the other ranks
/// evaluate. Prints the figures (JSON with `json`).
/// @throws ConfigError when built without MPI or started as one process
void runMpiBenchmark(int repeats, int evaluations, bool json);

}  // namespace dyret::cli
