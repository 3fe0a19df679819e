#include "render/povray/povray.h"

#include <algorithm>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/error.h"
#include "core/number_format.h"
#include "render/content_hash.h"

namespace flypath {

namespace fs = std::filesystem;

const EnumNames<RenderQuality>& renderQualityNames() {
    static const EnumNames<RenderQuality> names{{RenderQuality::Preview, "preview"},
                                                {RenderQuality::Final, "final"}};
    return names;
}

namespace {

std::string trim(const std::string& s) {
    const size_t first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos)
        return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        const size_t end = std::min(text.find('\n', start), text.size());
        lines.push_back(trim(text.substr(start, end - start)));
        start = end + 1;
    }
    return lines;
}

ChildProcess::Spec versionCommand(const fs::path& executable) {
    ChildProcess::Spec spec;
    spec.argv = {executable.string(), "--version"};
    spec.captureStderr = true;  // povray 3.7 prints its version on stderr
    return spec;
}

/// The `POV-Ray ...` line of a finished `povray --version`.
std::string versionLineOf(const ChildProcess& child) {
    // Only the version line: the rest names the user's home folder
    // ("cannot open the user configuration file /root/...").
    for (const std::string& line : splitLines(child.capturedStderr())) {
        if (line.rfind("POV-Ray ", 0) == 0)
            return line;
    }
    return "POV-Ray version unknown";
}

}  // namespace

fs::path requirePovray(const std::string& program) {
    return requireOnPath(program, "POV-Ray 3.7", kPovrayInstallHint);
}

PovrayIdentity::PovrayIdentity(fs::path executable) : executable_(std::move(executable)) {
    try {
        versionRun_.emplace(versionCommand(executable_));
    } catch (const Error&) {
        // Cannot run: the render will say so; the content hash still identifies it.
    }
}

const std::string& PovrayIdentity::get() const {
    std::call_once(once_, [this] {
        std::string line = "POV-Ray version unknown";
        if (versionRun_) {
            versionRun_->wait();
            line =
                versionRun_->status().signaled
                    ? povrayVersionLine(executable_)  // killed, e.g. with the thread that made it
                    : versionLineOf(*versionRun_);
            versionRun_.reset();
        }
        identity_ =
            line + "\ncontent " + fileContentHash(executable_).value_or(ContentHash().hex());
    });
    return identity_;
}

PovrayTool findPovray(const std::string& program) {
    PovrayTool tool;
    tool.executable = requirePovray(program);
    tool.identity = PovrayIdentity(tool.executable).get();
    return tool;
}

std::optional<std::string> povrayVersion(const std::string& program) {
    const std::optional<fs::path> onPath = findOnPath(program);
    if (!onPath)
        return std::nullopt;
    const std::string line = povrayVersionLine(*onPath);
    if (line.rfind("POV-Ray version unknown", 0) == 0)
        return std::nullopt;
    return trim(line.substr(8));
}

std::string povrayVersionLine(const fs::path& executable) {
    try {
        ChildProcess child(versionCommand(executable));
        child.wait();
        return versionLineOf(child);
    } catch (const Error&) {
        // Cannot run: the render will say so; the content hash still identifies it.
    }
    return "POV-Ray version unknown";
}

std::vector<fs::path> povrayLibraryPaths() {
    std::vector<fs::path> paths;
    std::ifstream ini("/etc/povray/3.7/povray.ini");
    std::string line;
    while (std::getline(ini, line)) {
        line = trim(line.substr(0, line.find(';')));
        const size_t equals = line.find('=');
        if (equals == std::string::npos || trim(line.substr(0, equals)) != "Library_Path")
            continue;
        std::string value = trim(line.substr(equals + 1));
        if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
            value = value.substr(1, value.size() - 2);
        }
        if (!value.empty())
            paths.emplace_back(value);
    }
    if (paths.empty()) {
        paths = {"/usr/share/povray-3.7", "/usr/share/povray-3.7/ini",
                 "/usr/share/povray-3.7/include"};
    }
    return paths;
}

std::vector<std::string> povrayPictureOptions(const PovrayFrameCommand& c) {
    std::vector<std::string> options = {"+FN", "+W" + std::to_string(c.width),
                                        "+H" + std::to_string(c.height)};
    if (c.quality == RenderQuality::Final) {
        // No jitter: the same frame must give the same pixels on every run.
        options.insert(options.end(), {"+A0.3", "+AM2", "+R3", "-J"});
    } else {
        options.emplace_back("-A");
    }
    return options;
}

std::string povrayClockOption(double time) {
    return "+K" + exactText(time);
}

std::vector<std::string> povrayImageOptions(const PovrayFrameCommand& c) {
    std::vector<std::string> options = povrayPictureOptions(c);
    options.push_back(povrayClockOption(c.time));
    return options;
}

std::vector<std::string> povrayArguments(const PovrayFrameCommand& c) {
    std::vector<std::string> args = {"-D", "+I" + c.sceneFile.string(),
                                     "+O" + c.outputFile.string()};
    for (std::string& option : povrayImageOptions(c))
        args.push_back(std::move(option));
    args.push_back(c.libraryIni.empty() ? "+L" + c.includeDir.string() : c.libraryIni.string());
    args.push_back("+WT" + std::to_string(c.threads));
    return args;
}

bool povrayIniCanName(const fs::path& folder) {
    const std::string& name = folder.native();
    return std::all_of(name.begin(), name.end(),
                       [](char c) { return c >= 0x20 && c < 0x7f && c != '"'; });
}

std::string povrayLibraryIniText(const fs::path& folder) {
    if (!povrayIniCanName(folder))
        throw InternalError("povrayLibraryIniText: an INI file cannot name '" + folder.string() +
                            "'");
    return "; Written by flypath for the povray processes of one run.\n"
           "Library_Path=\"" +
           folder.string() + "\"\n";
}

bool isHiddenPovrayWarning(const std::string& line) {
    return line.find("More than one camera in scene") != std::string::npos;
}

namespace {

bool startsMessage(const std::string& line) {
    if (line.empty() || line[0] == ' ')
        return false;
    for (const char* marker : {"Error", "error", "not permitted", "prohibit", "Permission denied",
                               "Render failed", "Cannot", "Warning:", "warning:",
                               // vfeSession's own errors, e.g. "Failed to parse INI file",
                               // "Timed out waiting for worker thread startup"
                               "Failed to", "Timed out"}) {
        if (line.find(marker) != std::string::npos)
            return true;
    }
    return false;
}

bool isHarmless(const std::string& message) {
    return isHiddenPovrayWarning(message) || message.find("assumed_gamma") != std::string::npos ||
           message.find("cannot open the user configuration file") != std::string::npos ||
           message.find("Warning Stream") != std::string::npos ||
           message.find("Error Stream") != std::string::npos;
}

}  // namespace

std::vector<std::string> povrayErrorLines(const std::string& log, size_t maxLines) {
    std::vector<std::string> messages;
    std::string current;
    size_t previousLength = 0;
    auto flush = [&] {
        if (!current.empty() && !isHarmless(current) && messages.size() < maxLines) {
            messages.push_back(current);
        }
        current.clear();
    };
    size_t start = 0;
    while (start < log.size()) {
        size_t end = log.find('\n', start);
        if (end == std::string::npos)
            end = log.size();
        std::string line = log.substr(start, end - start);
        start = end + 1;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        // POV-Ray wraps messages at 80 columns: at a space, which then starts
        // the next line, or, inside a long word (a file name), after exactly
        // 80 characters with nothing added.
        const bool hardWrapped = previousLength >= 80;
        previousLength = line.size();
        if (!current.empty() && hardWrapped) {
            current += line;
            continue;
        }
        if (!current.empty() && !line.empty() && line[0] == ' ' && !trim(line).empty()) {
            current += " " + trim(line);
            continue;
        }
        flush();
        if (startsMessage(line))
            current = trim(line);
    }
    flush();
    return messages;
}

std::string povrayIoRefusal(const std::string& log) {
    for (const std::string& message : povrayErrorLines(log, 64)) {
        if (message.find("not permitted") != std::string::npos ||
            message.find("prohibit") != std::string::npos ||
            message.find("Permission denied") != std::string::npos) {
            return message +
                   " (POV-Ray's file I/O restrictions in /etc/povray/3.7/povray.conf or "
                   "~/.povray/3.7/povray.conf refused it; keep the scene and its files in a "
                   "folder POV-Ray may read, e.g. under your home directory, and OUTDIR where it "
                   "may write)";
        }
    }
    return {};
}

bool povrayBlamesScene(const std::string& log) {
    return log.find("Parse Error") != std::string::npos || !povrayIoRefusal(log).empty();
}

std::vector<std::string> lastLogLines(const std::string& log, size_t count) {
    std::vector<std::string> lines;
    size_t end = log.size();
    while (end > 0 && lines.size() < count) {
        const size_t newline = log.rfind('\n', end - 1);
        const size_t begin = newline == std::string::npos ? 0 : newline + 1;
        std::string line = trim(log.substr(begin, end - begin));
        if (!line.empty())
            lines.insert(lines.begin(), std::move(line));
        if (newline == std::string::npos)
            break;
        end = newline;
    }
    return lines;
}

}  // namespace flypath
