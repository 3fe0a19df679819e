#include "cli/cli.h"

namespace flypath::cli {

CLI::Option* addOrientationOption(CLI::App& cmd, std::optional<OrientationMode>& mode,
                                  const std::string& help) {
    return addChoiceOption(cmd, "--orientation", mode, orientationModeNames(), help);
}

}  // namespace flypath::cli
