#include "commands/check_command.h"

#include <algorithm>
#include <ostream>
#include <sstream>

#include "core/messages.h"
#include "image_module/image_module.h"
#include "path/comfort_limits.h"
#include "path/judder.h"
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
    // Judder and the comfort limits under the file's own mode, the one that renders: their
    // warnings join the loader's.
    const PathSampler sampler(loaded.path, loaded.path.orientation);
    const PathJudder judder = measureJudder(sampler);
    const ComfortReport comfort =
        checkComfortLimits(sampler, loaded.path.limits.overriddenBy(options.limits));
    std::vector<Diagnostic> diagnostics = loaded.diagnostics;
    for (std::vector<Diagnostic> more :
         {judderWarnings(loaded.path, judder), limitWarnings(loaded.path, comfort)}) {
        for (Diagnostic& d : more)
            diagnostics.push_back(std::move(d));
    }
    warnings = diagnostics.size();
    std::ostringstream text;
    if (options.table) {
        printPathReport(text, loaded.path, buildPathReport(loaded.path), options.wide);
        printJudderTable(text, loaded.path, judder);
        printComfortReport(text, comfort);
    }
    // With a clearance check the map waits for its curve (below).
    if (!options.plotFile.empty() && !options.clearance) {
        imageModule().writePathMap(loaded.path, {loaded.path.orientation}, options.plotFile,
                                   nullptr);
        text << "\nwrote the map of the path to " << options.plotFile.string() << "\n";
    }
    if (warnings > 0) {
        text << "\n";
        printDiagnostics(text, diagnostics);
        text << "\n"
             << options.pathFile.string() << ": valid, " << warnings
             << (warnings == 1 ? " warning" : " warnings") << "\n";
    } else {
        text << "\n" << options.pathFile.string() << ": valid, no warnings\n";
    }
    out << text.str();
    out.flush();
    int code = static_cast<int>(warnings > 0 ? ExitCode::Warnings : ExitCode::Ok);
    if (options.clearance) {
        try {
            out << "\n";
            const ClearanceCurve curve = measureClearance(loaded.path, *options.clearance, err);
            code = std::max(code, reportClearance(loaded.path, curve, *options.clearance, out));
            if (!options.plotFile.empty()) {
                imageModule().writePathMap(loaded.path, {loaded.path.orientation}, options.plotFile,
                                           &curve);
                out << "wrote the map of the path and its clearance curve to "
                    << options.plotFile.string() << "\n";
            }
        } catch (const Error& e) {
            sayError(err) << e.what() << '\n';
            return static_cast<int>(e.code());
        }
        out.flush();
    }
    return code;
}

}  // namespace flypath
