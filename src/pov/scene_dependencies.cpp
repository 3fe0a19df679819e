#include "pov/scene_dependencies.h"

#include <set>
#include <string>
#include <system_error>

#include "core/error.h"
#include "core/input_file.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

struct QuotedName {
    std::string name;
    bool included = false;  ///< preceded by `#include`
};

// The quoted strings of a POV-Ray SDL text, outside comments (`//`, and
// nested `/* */` as POV-Ray allows), each marked when it follows `#include`.
std::vector<QuotedName> quotedNames(const std::string& text) {
    std::vector<QuotedName> names;
    int commentDepth = 0;
    bool afterInclude = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const char next = i + 1 < text.size() ? text[i + 1] : '\0';
        if (commentDepth > 0) {
            if (c == '*' && next == '/')
                --commentDepth, ++i;
            else if (c == '/' && next == '*')
                ++commentDepth, ++i;
            continue;
        }
        if (c == '/' && next == '*') {
            ++commentDepth;
            ++i;
        } else if (c == '/' && next == '/') {
            while (i < text.size() && text[i] != '\n')
                ++i;
        } else if (c == '#') {
            size_t j = i + 1;
            while (j < text.size() && (text[j] == ' ' || text[j] == '\t'))
                ++j;
            afterInclude = text.compare(j, 7, "include") == 0;
            if (afterInclude)
                i = j + 6;
        } else if (c == '"') {
            std::string name;
            size_t j = i + 1;
            for (; j < text.size() && text[j] != '"' && text[j] != '\n'; ++j) {
                if (text[j] == '\\' && j + 1 < text.size())
                    ++j;
                name += text[j];
            }
            names.push_back({name, afterInclude});
            afterInclude = false;
            i = j;
        } else if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
            afterInclude = false;
        }
    }
    return names;
}

/// A file a quoted name may mean: a regular file; for an `#include`, also a FIFO or
/// device, which POV-Ray would wait on or read for ever: kept, so that hashing it
/// refuses it (core/input_file.h) before anything renders.
bool isCandidate(const fs::path& p, bool included) {
    std::error_code ec;
    const fs::file_status status = fs::status(p, ec);
    if (ec)
        return false;
    return fs::is_regular_file(status) ||
           (included && fs::exists(status) && !fs::is_directory(status));
}

fs::path resolve(const QuotedName& quoted, const fs::path& sceneDir,
                 const std::vector<fs::path>& libraryPaths) {
    const std::string& name = quoted.name;
    if (name.empty() || name.size() > 4096)
        return {};
    const fs::path given(name);
    if (given.is_absolute())
        return isCandidate(given, quoted.included) ? given.lexically_normal() : fs::path();
    if (isCandidate(sceneDir / given, quoted.included))
        return (sceneDir / given).lexically_normal();
    for (const fs::path& dir : libraryPaths) {
        if (isCandidate(dir / given, quoted.included))
            return (dir / given).lexically_normal();
    }
    return {};
}

/// What `file` names, when it can be read: a FIFO, a device or a missing file
/// names nothing (whoever hashes it reports it). A scene file larger than flypath
/// reads whole is an error: its #includes would go unhashed.
std::string sceneText(const fs::path& file) {
    FileProblem problem;
    std::optional<std::string> text = readRegularFile(file, kDefaultMaxFileBytes, problem);
    if (!text && problem.kind == FileProblem::Kind::TooLarge) {
        throw Error(ExitCode::IoError, "'" + file.string() + "' " + problem.reason +
                                           " that flypath reads a scene file for its #includes");
    }
    return text.value_or("");
}

void collect(const fs::path& file, const fs::path& sceneDir,
             const std::vector<fs::path>& libraryPaths, std::set<fs::path>& seen,
             std::vector<fs::path>& out, bool parse) {
    if (!seen.insert(file).second)
        return;
    out.push_back(file);
    if (!parse)
        return;
    // A file that cannot be read stays in the list (whoever hashes it reports
    // it) and names nothing further.
    for (const QuotedName& q : quotedNames(sceneText(file))) {
        const fs::path found = resolve(q, sceneDir, libraryPaths);
        if (!found.empty())
            collect(found, sceneDir, libraryPaths, seen, out, q.included);
    }
}

}  // namespace

std::vector<fs::path> sceneDependencies(const fs::path& scene,
                                        const std::vector<fs::path>& libraryPaths) {
    std::vector<fs::path> out;
    std::set<fs::path> seen;
    const fs::path absolute = fs::absolute(scene).lexically_normal();
    collect(absolute, absolute.parent_path(), libraryPaths, seen, out, true);
    return out;
}

std::string portableDependencyName(const fs::path& file, const fs::path& scene,
                                   const std::vector<fs::path>& libraryPaths) {
    const fs::path absolute = fs::absolute(file).lexically_normal();
    const fs::path sceneDir = fs::absolute(scene).lexically_normal().parent_path();
    const fs::path inSceneDir = absolute.lexically_relative(sceneDir);
    if (!inSceneDir.empty() && *inSceneDir.begin() != "..")
        return inSceneDir.generic_string();
    // The deepest library folder holding it: the name an `#include` finds it by
    // (`colors.inc` in .../include, not `include/colors.inc` in its parent).
    std::string shortest;
    for (const fs::path& dir : libraryPaths) {
        const fs::path inLibrary =
            absolute.lexically_relative(fs::absolute(dir).lexically_normal());
        if (inLibrary.empty() || *inLibrary.begin() == "..")
            continue;
        const std::string name = inLibrary.generic_string();
        if (shortest.empty() || name.size() < shortest.size())
            shortest = name;
    }
    if (!shortest.empty())
        return "<library>/" + shortest;
    return inSceneDir.generic_string();
}

}  // namespace flypath
