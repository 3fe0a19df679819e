#pragma once
/// Command-line registration. Each subcommand lives in its own file: it
/// declares its flags on a CLI11 subcommand, fills its options struct, and sets
/// `run` to call the library. main() parses and calls `run` once.

#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "rotation/orientation_track.h"

namespace flypath::cli {

/// What main() calls after a successful parse; returns the exit code.
using CommandRunner = std::function<int()>;

/// Adds `--orientation MODE` to a command: one of the orientation modes (listed in the
/// help text and checked by CLI11, so a bad value is a usage error, exit 2). Sets `mode`
/// only when the flag is given.
CLI::Option* addOrientationOption(CLI::App& cmd, std::optional<OrientationMode>& mode,
                                  const std::string& help);

void addSampleCommand(CLI::App& app, CommandRunner& run);
void addCheckCommand(CLI::App& app, CommandRunner& run);
void addRenderCommand(CLI::App& app, CommandRunner& run);
void addEmitCommand(CLI::App& app, CommandRunner& run);
void addAssembleCommand(CLI::App& app, CommandRunner& run);
void addCompareCommand(CLI::App& app, CommandRunner& run);

}  // namespace flypath::cli
