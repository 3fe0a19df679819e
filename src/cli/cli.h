#pragma once
/// Command-line registration. Each subcommand lives in its own file: it
/// declares its flags on a CLI11 subcommand, fills its options struct, and sets
/// `run` to call the library. main() parses and calls `run` once.

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/render_command.h"
#include "core/enum_names.h"
#include "path/motion_settings.h"
#include "render/blender/blender_backend.h"
#include "render/render_options.h"
#include "rotation/orientation_track.h"

namespace flypath::cli {

/// What main() calls after a successful parse; returns the exit code.
using CommandRunner = std::function<int()>;

/// `--quiet` / `--verbose`, which every command takes (addVerbosityFlags);
/// main() owns it, the commands' run functions read it when they run.
enum class Verbosity { Quiet, Normal, Verbose };

/// Adds `-q,--quiet` and `-v,--verbose` (mutually exclusive) to `cmd`.
void addVerbosityFlags(CLI::App& cmd, Verbosity& verbosity);

/// `flypath --version`: flypath's version, the build, and the versions of
/// OpenImageIO and yaml-cpp it was built with and of the povray on PATH.
std::string versionText();

/// Accepts exactly one of `names`; its description is `{a,b,c}` (what --help
/// shows) and its message "unknown value 'SQUAD'; did you mean 'squad'?
/// Allowed: a, b, c".
CLI::Validator choiceValidator(const std::vector<std::string>& names);

/// Adds an option whose value is one of the names in `choices`: --help lists them
/// (`TEXT:{a,b,c}`), any other value is a usage error (exit 2), and `target` is set to the
/// chosen value only when the option is given. When `target` holds a value of the table
/// (not an optional), --help shows its name as the default.
template <class Value, class Target>
CLI::Option* addChoiceOption(CLI::App& cmd, const std::string& flags, Target& target,
                             const EnumNames<Value>& choices, const std::string& help) {
    std::vector<std::pair<std::string, std::size_t>> indexOfName;
    for (std::size_t i = 0; i < choices.entries().size(); ++i)
        indexOfName.emplace_back(std::string(choices.entries()[i].name), i);
    CLI::Option* option = cmd.add_option_function<std::size_t>(
        flags, [&target, &choices](std::size_t i) { target = choices.entries()[i].value; }, help);
    // CheckedTransformer turns a name into its index in the table. It would also take the
    // index itself ("1"), so choiceValidator, which CLI11 runs first (a transform added later
    // runs earlier), accepts the names alone; its message has a did-you-mean.
    option->transform(CLI::CheckedTransformer(indexOfName).description(""));
    option->transform(choiceValidator(choices.names()));
    option->type_name("TEXT");
    if constexpr (std::is_same_v<Target, Value>)
        option->default_str(std::string(choices.nameOf(target)));
    return option;
}

/// Number checks whose messages state the allowed range in words ("a whole
/// number from 1 to 2147483647, got 0"), where CLI11's own print a
/// 300-digit bound. Each also refuses nan, infinities and trailing text.
/// A whole number from `min` to `max`.
CLI::Validator wholeNumberFrom(long long min, long long max = 2147483647);
/// A finite number greater than 0.
CLI::Validator positiveFiniteNumber();
/// A finite number of seconds from 0 to `max`.
CLI::Validator secondsUpTo(double max);
/// Not an empty text.
CLI::Validator nonEmptyText();
/// A comma-separated list with no empty item ("a,b"; not "", ",", "a,,b", "a,").
CLI::Validator commaSeparatedItems();
/// The items of a comma-separated list, in order.
std::vector<std::string> splitCommaSeparated(const std::string& text);

/// `--progress`: auto (no value: a bar on a terminal, else lines), bar, lines, none.
const EnumNames<std::optional<ProgressStyle>>& progressNames();

/// Adds `--orientation MODE` to a command: one of the orientation modes, through
/// addChoiceOption. Sets `mode` only when the flag is given.
CLI::Option* addOrientationOption(CLI::App& cmd, std::optional<OrientationMode>& mode,
                                  const std::string& help);

/// The render options `render` and `compare` share, declared once so that
/// their help and checks agree.
/// `--progress auto|bar|lines|none`; auto (unset) is a bar on a terminal, else lines.
CLI::Option* addProgressOption(CLI::App& cmd, std::optional<ProgressStyle>& progress);
/// `--threads N`: render threads per povray process.
CLI::Option* addThreadsOption(CLI::App& cmd, int& threads);
/// `--crf N`: the MP4's H.264 quality, 0 to 51 (render, assemble and compare).
CLI::Option* addCrfOption(CLI::App& cmd, int& crf);
/// `--timeout S`: seconds one attempt of a frame may take (0: no limit).
CLI::Option* addTimeoutOption(CLI::App& cmd, double& seconds);
/// `--povray PROGRAM`: a name on PATH or a path.
CLI::Option* addPovrayOption(CLI::App& cmd, std::string& program);
/// `--dof-samples N`: rays per pixel through the lens, overriding the path's `dof_samples`
/// (render, emit, compare).
CLI::Option* addDofSamplesOption(CLI::App& cmd, std::optional<int>& samples);
/// `--keep-going`: render every frame even when the first ones fail alike in the scene.
CLI::Option* addKeepGoingFlag(CLI::App& cmd, bool& keepGoing);
/// `--blender PROGRAM`: a name on PATH or a path.
CLI::Option* addBlenderOption(CLI::App& cmd, std::string& program);
/// `--renderer povray|blender`, for a path whose scene names both.
CLI::Option* addRendererChoiceOption(CLI::App& cmd, std::optional<Renderer>& renderer);
/// `--renderer`, `--blender`, `--engine` and `--samples`, as `render` takes them: which
/// renderer draws the path, and Blender's program and settings.
void addRendererOptions(CLI::App& cmd, std::optional<Renderer>& renderer,
                        BlenderRenderOptions& blender);
/// `--start-number K`: the number in the file name of frame 0 (render and emit).
CLI::Option* addStartNumberOption(CLI::App& cmd, int& startNumber);
/// `--frames SPEC` (0-99, 0-99x2, 5,9,20-30), not empty; `what` starts the help text.
CLI::Option* addFramesOption(CLI::App& cmd, std::string& spec, const std::string& what);

/// `--clearance D`, `--clearance-steps K` and `--clearance-csv FILE` (check, render,
/// compare): what a clearance check measures (commands/clearance_check.h). `measures`
/// ends the --clearance help ("report every run closer than D ...").
void addClearanceOptions(CLI::App& cmd, ClearanceCheckOptions& clearance, const std::string& what);
/// The clearance check the command line asks for: `clearance` when --clearance was given
/// (verbose as `verbosity` says), none otherwise; throws CLI::ValidationError for
/// --clearance-steps or --clearance-csv without it.
std::optional<ClearanceCheckOptions> clearanceRequested(const CLI::App& cmd,
                                                        const ClearanceCheckOptions& clearance,
                                                        Verbosity verbosity);

/// `--max-angular-speed DEG/S`, `--max-angular-accel DEG/S^2`, `--max-speed U/S` and
/// `--max-accel U/S^2` (check and retime): each sets its limit only when given.
void addLimitOptions(CLI::App& cmd, ComfortLimits& limits);

void addSampleCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addExportCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addImportCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addCheckCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addRetimeCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addRenderCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addEmitCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addAssembleCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addCompareCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addFitCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addStatusCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);
void addFarmCommand(CLI::App& app, CommandRunner& run, const Verbosity& verbosity);

}  // namespace flypath::cli
