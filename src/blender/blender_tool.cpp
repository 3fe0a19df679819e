#include "blender/blender_tool.h"

#include <optional>

#include "core/error.h"

namespace flypath::blender {

std::filesystem::path findBlender(const std::string& program) {
    const std::optional<std::filesystem::path> found = findOnPath(program);
    if (!found) {
        throw Error(ExitCode::ToolMissing, "'" + program +
                                               "' (Blender 3.4) is not installed or not on PATH; "
                                               "install it with: " +
                                               kBlenderInstallHint);
    }
    return *found;
}

ExitStatus runBlender(const std::filesystem::path& blender, const std::vector<std::string>& args,
                      const std::filesystem::path& log) {
    ChildProcess::Spec spec;
    spec.argv = {blender.string(), "-b", "--factory-startup", "-Y"};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.outputFile = log;
    ChildProcess child(spec);
    child.wait();
    return child.status();
}

}  // namespace flypath::blender
