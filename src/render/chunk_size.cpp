#include "render/chunk_size.h"

#include <algorithm>
#include <cmath>

namespace flypath {

int automaticChunkFrames(int unfinished, int processes, const ProcessCosts& costs,
                         double frameCpuSeconds) {
    if (unfinished <= 1 || processes <= 0)
        return 1;
    const int balanced = (unfinished + processes - 1) / processes;
    if (frameCpuSeconds <= 0.0)
        return costs.startWallSeconds >= 1.0 ? balanced
                                             : std::min(balanced, kUnmeasuredChunkFrames);
    const double useful = std::ceil(costs.startCpuSeconds / (kChunkStartShare * frameCpuSeconds));
    return std::max(1, static_cast<int>(std::min<double>(balanced, std::max(1.0, useful))));
}

}  // namespace flypath
