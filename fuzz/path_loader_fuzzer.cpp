// libFuzzer target: a path file's bytes through the whole loader (YAML parse,
// schema, key checks, the checks of every orientation mode) and every
// diagnostic formatted as `check` prints it. Any crash, leak, UB report or
// input slower than the runner's -timeout is a bug (fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "path/path_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // A file name in a folder that does not exist, so that `scene:` never
    // resolves to a real file whatever the input says.
    const flypath::PathLoadResult result =
        flypath::parsePathText(text, "/nonexistent-fuzz-dir/path.yaml");
    std::size_t length = 0;
    for (const flypath::Diagnostic& d : result.diagnostics)
        length += flypath::formatDiagnostic(d).size();
    if (!flypath::hasErrors(result.diagnostics)) {
        // A valid path: the checks `sample --orientation` and `compare` run
        // for the modes the file does not name.
        for (const flypath::OrientationMode mode : flypath::allOrientationModes()) {
            for (const flypath::Diagnostic& d : flypath::checkPathForMode(result.path, mode))
                length += flypath::formatDiagnostic(d).size();
        }
    }
    return length == static_cast<std::size_t>(-1);  // keeps the work observable; always 0
}
