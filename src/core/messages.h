#pragma once
/// The lines flypath writes on its error stream, always given explicitly (no
/// global stream): "flypath: warning: ...", "flypath: note: ...",
/// "flypath: error: ..." and "flypath: ..." for what it did or is doing. Each
/// helper writes its prefix and returns the stream for the rest of the line,
/// which the caller ends with '\n':
///
///     warn(err) << manifest << " is damaged; rendering every frame again\n";
///
/// A message built as text first (a policy's verdict, a returned note) takes
/// its prefix from messageLine. Located problems in input files are
/// Diagnostics (core/error.h), and what ends a command is an exception that
/// core/exit_status.h prints.

#include <iosfwd>
#include <string>
#include <string_view>

namespace flypath {

enum class MessageKind {
    Plain,    ///< "flypath: "
    Note,     ///< "flypath: note: "
    Warning,  ///< "flypath: warning: "
    Error,    ///< "flypath: error: "
};

/// The prefix of a line of `kind`.
std::string_view messagePrefix(MessageKind kind);

/// "flypath: " written on `err`; returns `err`.
std::ostream& say(std::ostream& err);
/// "flypath: note: " written on `err`; returns `err`.
std::ostream& note(std::ostream& err);
/// "flypath: warning: " written on `err`; returns `err`.
std::ostream& warn(std::ostream& err);
/// "flypath: error: " written on `err`; returns `err`.
std::ostream& sayError(std::ostream& err);

/// `text` behind the prefix of `kind`, without a newline.
std::string messageLine(MessageKind kind, std::string_view text);

}  // namespace flypath
