#include "commands/check_command.h"

#include <ostream>
#include <sstream>

#include "image_module/image_module.h"
#include "path/path_file.h"
#include "path/path_report.h"

namespace flypath {

int runCheck(const CheckOptions& options, std::ostream& out, std::ostream& err) {
    const PathLoadResult loaded = loadPathFile(options.pathFile);
    std::size_t errors = 0;
    std::size_t warnings = 0;
    for (const Diagnostic& d : loaded.diagnostics) {
        (d.severity == Severity::Error ? errors : warnings) += 1;
    }
    if (errors > 0) {
        printDiagnostics(err, loaded.diagnostics);
        err << options.pathFile.string() << ": " << errors << (errors == 1 ? " error" : " errors")
            << ", " << warnings << (warnings == 1 ? " warning" : " warnings") << "\n";
        return static_cast<int>(ExitCode::BadInput);
    }
    std::ostringstream text;
    if (options.table)
        printPathReport(text, loaded.path, buildPathReport(loaded.path), options.wide);
    if (!options.plotFile.empty()) {
        imageModule().writePathMap(loaded.path, {loaded.path.orientation}, options.plotFile);
        text << "\nwrote the map of the path to " << options.plotFile.string() << "\n";
    }
    if (warnings > 0) {
        text << "\n";
        printDiagnostics(text, loaded.diagnostics);
        text << "\n"
             << options.pathFile.string() << ": valid, " << warnings
             << (warnings == 1 ? " warning" : " warnings") << "\n";
    } else {
        text << "\n" << options.pathFile.string() << ": valid, no warnings\n";
    }
    out << text.str();
    out.flush();
    return static_cast<int>(warnings > 0 ? ExitCode::Warnings : ExitCode::Ok);
}

}  // namespace flypath
