#pragma once

namespace dyret {

/// Makes the calling thread, and the threads it starts from now on, yield to the window: a nice
/// value of 10 on Linux (threads inherit it). The evolution's evaluations are long and
/// many; the UI thread's few milliseconds per frame must not wait behind them.
void lowerCurrentThreadPriority(int nice = 10);

}  // namespace dyret
