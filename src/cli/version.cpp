#include <string>

#include "cli/cli.h"
#include "core/version.h"
#include "render/povray/povray.h"

namespace flypath::cli {

std::string versionText() {
    // The first line keeps the format scripts read: "flypath X.Y.Z".
    std::string text = std::string("flypath ") + kVersion + "\n";
    text += std::string("build: ") + (*kBuildType ? kBuildType : "(no build type)") + ", " +
            kCompiler + ", C++17\n";
    text += std::string("OpenImageIO ") + kOpenImageIOVersion + " (built with)\n";
    text += std::string("yaml-cpp ") + kYamlCppVersion + " (built with)\n";
    const std::optional<std::string> povray = povrayVersion();
    text += povray
                ? "POV-Ray " + *povray + " (povray on PATH)"
                : std::string("POV-Ray: not found on PATH (install: ") + kPovrayInstallHint + ")";
    return text;
}

}  // namespace flypath::cli
