#include "core/exact_number.h"

#include <cmath>
#include <cstdio>

namespace flypath {

std::string exactNumber(double value, const char* destination) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    if (!std::isfinite(value)) {
        throw NonFiniteOutput(std::string("a non-finite number (") + buffer +
                              ") was about to be written into " + destination +
                              "; the path's checks should have refused its input");
    }
    return buffer;
}

}  // namespace flypath
