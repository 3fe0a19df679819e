#pragma once
/// Independent tasks shared among threads: what `check` uses to spread a long
/// path's per-segment work over the CPUs flypath may use (core/usable_cpus.h).

#include <cstddef>
#include <functional>

namespace flypath {

/// Runs task(0) .. task(count - 1), each once, on up to `threads` threads (the
/// calling one among them), handed out in order as threads come free. A task
/// that writes only its own results gives the same results with any number of
/// threads. The exception of the lowest-numbered task that throws is rethrown
/// here, after every task has run (so it too is the same on any number of
/// threads); fewer threads run when no more can be started.
void runTasks(std::size_t count, int threads, const std::function<void(std::size_t)>& task);

}  // namespace flypath
