#pragma once
/// Command-line registration. Each subcommand lives in its own file: it
/// declares its flags on a CLI11 subcommand, fills its options struct, and sets
/// `run` to call the library. main() parses and calls `run` once.

#include <functional>

#include <CLI/CLI.hpp>

namespace flypath::cli {

/// What main() calls after a successful parse; returns the exit code.
using CommandRunner = std::function<int()>;

void addSampleCommand(CLI::App& app, CommandRunner& run);
void addCheckCommand(CLI::App& app, CommandRunner& run);
void addRenderCommand(CLI::App& app, CommandRunner& run);
void addEmitCommand(CLI::App& app, CommandRunner& run);
void addAssembleCommand(CLI::App& app, CommandRunner& run);
void addCompareCommand(CLI::App& app, CommandRunner& run);

}  // namespace flypath::cli
