#pragma once
/// CLI11's parse errors in flypath's words: `flypath: error: ...` like every
/// other error, with a did-you-mean for a mistyped command or option.

#include <string>

#include <CLI/CLI.hpp>

namespace flypath::cli {

/// The message for a parse error that is not --help or --version, after
/// `app.parse` threw `e` (`args` are the command line's arguments after the
/// program name): one line, without the `flypath: error: ` prefix.
std::string describeParseError(const CLI::App& app, const CLI::ParseError& e,
                               const std::vector<std::string>& args);

/// Every spelling of every option of `command` (`--frames`, `-j`, `--jobs`).
std::vector<std::string> optionNames(const CLI::App& command);

}  // namespace flypath::cli
