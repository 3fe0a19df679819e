#include "path/path_file.h"

#include <algorithm>

#include "core/input_file.h"
#include "path/path_checks.h"
#include "path/path_parser.h"
#include "path/yaml_documents.h"

namespace flypath {
namespace {

void sortByLocation(std::vector<Diagnostic>& diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         if (a.where.line != b.where.line)
                             return a.where.line < b.where.line;
                         return a.where.column < b.where.column;
                     });
}

}  // namespace

PathLoadResult parsePathText(const std::string& yamlText, const std::filesystem::path& fileName) {
    PathLoadResult result;
    Reporter reporter(fileName.empty() ? std::string("<path>") : fileName.string());
    YamlDocuments documents;
    try {
        documents = loadYamlDocuments(yamlText);  // YAML::LoadAll can loop forever
    } catch (const YAML::Exception& e) {
        reporter.error(e.mark, "YAML syntax error: " + e.msg);
        result.diagnostics = std::move(reporter.diagnostics());
        return result;
    }
    for (const YAML::Mark& other : documents.others) {
        reporter.error(other,
                       "a path file holds one YAML document; this is another one (after '---')");
    }
    PathParser parser(reporter, fileName);
    parser.parse(documents.first.root());
    CameraPath& path = parser.path();

    std::vector<Diagnostic> modeChecks =
        reporter.hasErrors() ? lookAtRequirementErrors(path, path.orientation, parser.keyHasForm())
                             : checkPathForMode(path, path.orientation);
    for (Diagnostic& d : modeChecks)
        reporter.diagnostics().push_back(std::move(d));

    result.diagnostics = std::move(reporter.diagnostics());
    sortByLocation(result.diagnostics);
    result.path = std::move(path);
    return result;
}

PathLoadResult loadPathFile(const std::filesystem::path& file) {
    std::string text;
    try {
        text = readInputFile(file, "the path file", kMaxPathFileBytes);
    } catch (const Error& e) {
        // A diagnostic of the file, like its other problems.
        PathLoadResult result;
        result.path.file = file;
        SourceLocation where;
        where.file = file.string();
        result.diagnostics.push_back({Severity::Error, where, e.what()});
        return result;
    }
    return parsePathText(text, file);
}

CameraPath loadPathFileOrThrow(const std::filesystem::path& file,
                               std::vector<Diagnostic>* warnings) {
    PathLoadResult result = loadPathFile(file);
    if (hasErrors(result.diagnostics))
        throw InputError(std::move(result.diagnostics));
    if (warnings) {
        for (Diagnostic& d : result.diagnostics)
            warnings->push_back(std::move(d));
    }
    return std::move(result.path);
}

CameraPath loadPathFileForMode(const std::filesystem::path& file,
                               const std::optional<OrientationMode>& mode,
                               std::vector<Diagnostic>* warnings) {
    std::vector<Diagnostic> fileWarnings;
    CameraPath path = loadPathFileOrThrow(file, &fileWarnings);
    if (mode && *mode != path.orientation) {
        // Every warning of a valid file comes from checkPathForMode (the
        // structural checks only produce errors), so recomputing them for the
        // chosen mode loses nothing.
        fileWarnings = checkPathForMode(path, *mode);
        if (hasErrors(fileWarnings))
            throw InputError(std::move(fileWarnings));
        path.orientation = *mode;
    }
    if (warnings) {
        for (Diagnostic& d : fileWarnings)
            warnings->push_back(std::move(d));
    }
    return path;
}

}  // namespace flypath
