#pragma once
/// Errors and diagnostics shared by every stage. Library code throws or returns
/// these; only the command layer turns them into a message and an exit code.

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace flypath {

/// The process exit codes flypath documents (README, "Exit codes").
enum class ExitCode : int {
    Ok = 0,
    Warnings = 1,        ///< `check`: the path is valid but has warnings.
    BadInput = 2,        ///< Invalid path file, arguments or scene: nothing was written.
    FramesFailed = 3,    ///< Some frames failed to render; the others were kept.
    ToolMissing = 4,     ///< povray (or another required program) is not installed.
    IoError = 5,         ///< A file or directory could not be read or written.
    InternalError = 70,  ///< A bug in flypath: an exception it never means to throw (EX_SOFTWARE).
    Interrupted = 130,   ///< SIGINT/SIGTERM: children stopped, finished frames kept.
};

/// A place in a source file, 1-based as editors show it. line == 0 means "no position".
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

enum class Severity { Warning, Error };

/// One problem found in an input file, printed as `FILE:LINE:COL: error: message`.
struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLocation where;
    std::string message;
};

/// `FILE:LINE:COL: error: message` (or without LINE:COL when unknown).
std::string formatDiagnostic(const Diagnostic& d);

/// Prints each diagnostic as formatDiagnostic does, one per line.
void printDiagnostics(std::ostream& out, const std::vector<Diagnostic>& diagnostics);

/// True when any diagnostic is an error.
bool hasErrors(const std::vector<Diagnostic>& diagnostics);

// Error kinds. Three mean something, and flypath throws only these:
// - Error: the input, a file, a program or a signal stopped the command; it
//   carries the exit code it ends the process with (BadInput, IoError, ...).
// - InputError: an Error(BadInput) with every located Diagnostic found.
// - InternalError: a bug in flypath (a broken invariant, a caller that broke
//   a precondition), never the user's fault: exit 70 with a "please report"
//   message. FLYPATH_CHECK (core/check.h) throws it. It is a std::logic_error,
//   as are std::invalid_argument (what the rotation math throws for keys its
//   caller should have refused) and every other logic_error: main reports each
//   as an internal error.
// A bool return answers a question ("is this frame whole?"); a failure that
// needs a message is one of the above.

/// An error that carries the exit code it should end the process with.
class Error : public std::runtime_error {
  public:
    Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ExitCode code() const { return code_; }

  private:
    ExitCode code_;
};

/// A bug in flypath: reported as "flypath: internal error: MESSAGE", exit 70.
class InternalError : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

/// Thrown by loaders when an input has errors; carries every diagnostic found.
class InputError : public Error {
  public:
    explicit InputError(std::vector<Diagnostic> diagnostics);
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

  private:
    std::vector<Diagnostic> diagnostics_;
};

}  // namespace flypath
