#include "core/huge_page_heap.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace flypath {

namespace {

constexpr const char* kTunables = "GLIBC_TUNABLES";
constexpr std::string_view kHugePageHeap = "glibc.malloc.hugetlb=1";
/// Set for the restarted process: "=VALUE" when GLIBC_TUNABLES was VALUE, "-" when
/// it was unset.
constexpr const char* kRestarted = "FLYPATH_HUGE_PAGE_RESTART";

std::string kernelThpMode() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// GLIBC_TUNABLES back as it was before the restart.
void restoreTunables(const char* saved) {
    if (saved[0] == '=')
        ::setenv(kTunables, saved + 1, 1);
    else
        ::unsetenv(kTunables);
    ::unsetenv(kRestarted);
}

}  // namespace

bool readsManifests(std::string_view command) {
    return command == "render" || command == "status" || command == "compare";
}

std::optional<std::string> hugePageTunables(const char* current, std::string_view thpMode) {
    if (thpMode.find("[madvise]") == std::string_view::npos)
        return std::nullopt;
    const std::string_view now = current ? current : "";
    if (now.find("glibc.malloc.hugetlb") != std::string_view::npos)
        return std::nullopt;
    return now.empty() ? std::string(kHugePageHeap)
                       : std::string(now) + ":" + std::string(kHugePageHeap);
}

void restartWithHugePageHeap(int argc, char** argv) {
    if (const char* saved = std::getenv(kRestarted)) {
        restoreTunables(saved);
        return;
    }
    if (argc < 2 || !readsManifests(argv[1]))
        return;
    const char* current = std::getenv(kTunables);
    const std::optional<std::string> tunables = hugePageTunables(current, kernelThpMode());
    if (!tunables)
        return;
    const std::string saved = current ? std::string("=") + current : std::string("-");
    ::setenv(kRestarted, saved.c_str(), 1);
    ::setenv(kTunables, tunables->c_str(), 1);
    ::execv("/proc/self/exe", argv);
    restoreTunables(saved.c_str());  // no restart (no /proc): run as started
}

}  // namespace flypath
