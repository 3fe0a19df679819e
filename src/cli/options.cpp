#include "cli/cli.h"

namespace flypath::cli {

CLI::Option* addOrientationOption(CLI::App& cmd, std::optional<OrientationMode>& mode,
                                  const std::string& help) {
    std::vector<std::string> names;
    for (const OrientationMode m : allOrientationModes())
        names.emplace_back(toString(m));
    return cmd
        .add_option_function<std::string>(
            "--orientation",
            [&mode](const std::string& name) {
                OrientationMode parsed{};
                if (parseOrientationMode(name, parsed))
                    mode = parsed;
            },
            help)
        ->check(CLI::IsMember(names));
}

}  // namespace flypath::cli
