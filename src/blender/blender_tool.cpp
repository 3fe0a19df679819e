#include "blender/blender_tool.h"

#include <optional>
#include <sstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flypath::blender {

std::filesystem::path findBlender(const std::string& program) {
    return requireOnPath(program, "Blender 3.4", kBlenderInstallHint);
}

std::string blenderVersionLine(const std::filesystem::path& blender,
                               const std::filesystem::path& scratch) {
    ChildProcess::Spec spec;
    spec.argv = {blender.string(), "--version"};
    spec.outputFile = scratch;
    std::string output;
    try {
        ChildProcess child(spec);
        child.wait();
        output = tryReadWholeFile(scratch).value_or("");
    } catch (const Error&) {
        // Cannot run: the render will say so; the content hash still identifies it.
    }
    std::error_code ec;
    std::filesystem::remove(scratch, ec);
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("Blender ", 0) == 0)
            return line;
    }
    return "Blender version unknown";
}

std::vector<std::string> blenderCommand(const std::filesystem::path& blender,
                                        const std::vector<std::string>& args) {
    std::vector<std::string> argv{blender.string(), "-b", "--factory-startup", "-Y"};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
}

ExitStatus runBlender(const std::filesystem::path& blender, const std::vector<std::string>& args,
                      const std::filesystem::path& log, const std::function<bool()>& interrupted) {
    ChildProcess::Spec spec;
    spec.argv = blenderCommand(blender, args);
    spec.outputFile = log;
    ChildProcess child(spec);
    if (!waitOrStopChildren({&child}, interrupted))
        throw Error(ExitCode::Interrupted, "interrupted while Blender ran");
    return child.status();
}

}  // namespace flypath::blender
