#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace dyret {

/// Runs work(i) for i in [0, count) on `threads` threads (1: on the calling thread), each index
/// once, handing indices out as threads become free. The first exception thrown by any work item
/// stops the handing out and is rethrown here once every thread has finished. Once `halt`
/// (optional) is true no further index is handed out; those already started finish.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& work,
                 const std::atomic<bool>* halt = nullptr);

}  // namespace dyret
