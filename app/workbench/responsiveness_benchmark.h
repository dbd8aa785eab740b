#pragma once

namespace dyret {

class MainWindow;

/// --measure-responsiveness: shows the window, evolves the P3 preset on one thread beside it for
/// `seconds` and prints the UI's longest and median stall and the 3D view's frames per second
/// (JSON on stdout). Returns the exit code.
int runResponsivenessBenchmark(MainWindow& window, int seconds);

}  // namespace dyret
