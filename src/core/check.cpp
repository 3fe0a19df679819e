#include "core/check.h"

#include <cstring>

#include "core/error.h"

namespace flypath {

void checkFailed(const char* condition, const std::string& message, const char* file, int line) {
    // __FILE__ is the compiler's path (absolute, or relative to the build
    // folder): name the file from the repository's top folder on, so a report
    // reads the same from every machine.
    const char* name = file;
    for (const char* top : {"src/", "tests/", "bench/", "fuzz/"}) {
        for (const char* at = std::strstr(file, top); at != nullptr;
             at = std::strstr(at + 1, top)) {
            if ((at == file || at[-1] == '/') && at > name)
                name = at;
        }
    }
    std::string text =
        std::string("check failed at ") + name + ":" + std::to_string(line) + ": " + condition;
    if (!message.empty())
        text += " (" + message + ")";
    throw InternalError(text);
}

}  // namespace flypath
