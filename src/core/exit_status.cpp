#include "core/exit_status.h"

#include <exception>
#include <filesystem>
#include <ostream>
#include <string>

#include "core/error.h"
#include "core/messages.h"
#include "core/version.h"

namespace flypath {
namespace {

int reportInternalError(const std::string& what, std::ostream& err) {
    say(err) << "internal error: " << what << '\n';
    say(err) << "this is a bug in flypath " << kVersion
             << ", not a problem with your input or files. Please report it to flypath's "
                "maintainers with the command line, this message and the input files.\n";
    return static_cast<int>(ExitCode::InternalError);
}

}  // namespace

int runReportingErrors(const std::function<int()>& command, std::ostream& err) {
    try {
        return command();
    } catch (const InputError& e) {
        printDiagnostics(err, e.diagnostics());
        return static_cast<int>(e.code());
    } catch (const Error& e) {
        if (e.code() == ExitCode::InternalError) {
            return reportInternalError(e.what(), err);
        }
        sayError(err) << e.what() << '\n';
        return static_cast<int>(e.code());
    } catch (const std::filesystem::filesystem_error& e) {
        // A file operation that failed, not a bug: the library means to turn these
        // into Error(IoError) itself, and this keeps their exit code if one slips by.
        sayError(err) << e.what() << '\n';
        return static_cast<int>(ExitCode::IoError);
    } catch (const std::exception& e) {
        return reportInternalError(e.what(), err);
    } catch (...) {
        return reportInternalError("an exception that is not a std::exception", err);
    }
}

}  // namespace flypath
