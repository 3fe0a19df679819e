#include "render/chunk_size.h"

#include <algorithm>
#include <cmath>

namespace flypath {

int automaticChunkFrames(int remaining, int processes, const ProcessCosts& costs,
                         double frameCpuSeconds) {
    if (remaining <= 1 || processes <= 0)
        return 1;
    const int balanced = (remaining + processes - 1) / processes;
    if (frameCpuSeconds <= 0.0)
        return costs.startWallSeconds >= 1.0 ? balanced : 1;
    const double useful = std::ceil(costs.startCpuSeconds / (kChunkStartShare * frameCpuSeconds));
    return std::max(1, static_cast<int>(std::min<double>(balanced, std::max(1.0, useful))));
}

}  // namespace flypath
