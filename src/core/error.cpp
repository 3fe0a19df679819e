#include "core/error.h"

#include <algorithm>
#include <ostream>

namespace flypath {

std::string formatDiagnostic(const Diagnostic& d) {
    std::string out = d.where.file.empty() ? std::string("flypath") : d.where.file;
    if (d.where.line > 0) {
        out += ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.column);
    }
    out += d.severity == Severity::Error ? ": error: " : ": warning: ";
    out += d.message;
    return out;
}

void printDiagnostics(std::ostream& out, const std::vector<Diagnostic>& diagnostics) {
    for (const Diagnostic& d : diagnostics)
        out << formatDiagnostic(d) << '\n';
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

static std::string summarize(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) {
        if (!text.empty())
            text += '\n';
        text += formatDiagnostic(d);
    }
    return text;
}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : Error(ExitCode::BadInput, summarize(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace flypath
