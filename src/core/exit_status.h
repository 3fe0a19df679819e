#pragma once
/// The top of every command: what it throws becomes one message and one exit code.

#include <functional>
#include <iosfwd>

namespace flypath {

/// Runs `command` and returns its exit code. What it throws is printed on `err`
/// and becomes the exit code: an InputError's diagnostics (one per line) and its
/// code, an Error's message and code, a std::filesystem::filesystem_error as
/// ExitCode::IoError, and anything else, which flypath never means to throw, as
/// ExitCode::InternalError with a message that says it is a bug and how to
/// report it.
int runReportingErrors(const std::function<int()>& command, std::ostream& err);

}  // namespace flypath
