// runTasks (core/parallel_tasks.h): every task once, whatever the thread count,
// and a task's exception reaches the caller.

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/parallel_tasks.h"

using namespace flypath;

TEST_CASE("runTasks runs every task once on any number of threads", "[core]") {
    for (int threads : {0, 1, 2, 3, 8}) {
        for (std::size_t count : {0u, 1u, 2u, 7u, 1000u}) {
            std::vector<int> runs(count, 0);
            std::atomic<std::size_t> total{0};
            runTasks(count, threads, [&](std::size_t i) {
                runs[i] += 1;  // each task writes only its own slot
                total += i;
            });
            INFO(threads << " threads, " << count << " tasks");
            CHECK(std::count(runs.begin(), runs.end(), 1) == static_cast<long>(count));
            CHECK(total == count * (count == 0 ? 0 : count - 1) / 2);
        }
    }
}

TEST_CASE("runTasks rethrows a task's exception after the others finish", "[core]") {
    for (int threads : {1, 2, 4}) {
        std::vector<int> runs(100, 0);
        CHECK_THROWS_WITH(runTasks(100, threads,
                                   [&](std::size_t i) {
                                       runs[i] = 1;
                                       if (i == 37)
                                           throw std::runtime_error("task 37 failed");
                                   }),
                          "task 37 failed");
        // The other tasks still ran: a failure does not leave half the results unset.
        CHECK(std::count(runs.begin(), runs.end(), 1) == 100);
    }
}

TEST_CASE("runTasks rethrows the lowest failing task's exception on any number of threads",
          "[core]") {
    // status names the first bad frame whatever the machine's cores (issue 22).
    for (int threads : {1, 2, 4, 8}) {
        INFO(threads << " threads");
        CHECK_THROWS_WITH(runTasks(200, threads,
                                   [](std::size_t i) {
                                       if (i % 50 == 13)
                                           throw std::runtime_error("task " + std::to_string(i));
                                   }),
                          "task 13");
    }
}
