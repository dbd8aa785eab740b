#pragma once

namespace dyret {

class MainWindow;

/// --measure-responsiveness: shows the window, evolves the P3 preset on `evolution_threads`
/// threads beside it (0: idle, no evolution) with `load` extra CPU-bound threads of normal
/// priority (another program hogging the cores) for `seconds`, and prints the UI's longest and
/// median stall and the 3D view's frames per second (JSON on stdout). Returns the exit code.
int runResponsivenessBenchmark(MainWindow& window, int seconds, int evolution_threads, int load);

}  // namespace dyret
