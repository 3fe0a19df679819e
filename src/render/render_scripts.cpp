#include "render/render_scripts.h"

#include <algorithm>

#include "core/error.h"
#include "core/number_format.h"
#include "core/quoting.h"
#include "render/output_layout.h"
#include "render/povray/povray.h"
#include "render/povray/povray_jobs.h"

namespace flypath {

std::string filledScript(std::string_view text, const std::string& values) {
    const std::string_view marker = "\n# @values";
    const std::size_t at = text.find(marker);
    if (at == std::string_view::npos)
        throw InternalError("an embedded script has no '# @values' line");
    const std::size_t end = text.find('\n', at + 1);
    return std::string(text.substr(0, at + 1)) + values +
           std::string(end == std::string_view::npos ? "" : text.substr(end + 1));
}

namespace {

/// `subframes_of N`: a motion-blurred frame's sub-frame count and first and last clock
/// (FrameJob::subframeTimes), else subframes=0.
std::string subframesFunction(const std::vector<FrameJob>& jobs) {
    std::string text =
        "# A motion-blurred frame's sub-frames and their first and last clock; 0: sharp.\n"
        "subframes_of() {\n  case $1 in\n";
    for (const FrameJob& job : jobs) {
        if (job.subframeTimes.empty())
            continue;
        text += "    " + std::to_string(job.frame) +
                ") subframes=" + std::to_string(job.subframeTimes.size()) +
                " first=" + exactNumber(job.subframeTimes.front(), "render.sh") +
                " last=" + exactNumber(job.subframeTimes.back(), "render.sh") + " ;;\n";
    }
    return text + "    *) subframes=0 ;;\n  esac\n}\n";
}

}  // namespace

std::string renderScript(const RenderSetup& setup, const RenderOptions& options,
                         const std::vector<FrameJob>& jobs, const std::string& povray,
                         const std::string& library) {
    std::string script = "default_povray=" + shellQuote(povray) + "\n";
    // +WT: the threads `render` gives a process, before its last wave (render_runner.cpp).
    script += "default_threads=" + std::to_string(std::max(1, options.threadsPerProcess)) + "\n";
    std::string common;
    const std::vector<std::string> image =
        jobs.empty() ? std::vector<std::string>{}
                     : povrayImageOptions(frameCommand(setup, options, jobs.front()));
    for (const std::string& option : image) {
        if (option.rfind("+K", 0) != 0)
            common += (common.empty() ? "" : " ") + option;
    }
    // Frame files are named as `flypath render` names them (OutputLayout).
    const FrameNaming naming = options.naming.value_or(FrameNaming{});
    script += "name_format='frame_%0" + std::to_string(naming.digits) + "d'\n";
    // Frame N is file number N + start_number (`--start-number`); FRAMES count from 0.
    script += "start_number=" + std::to_string(naming.startNumber) + "\n";
    script +=
        "# A frame's file name without its extension.\n"
        "name_of() { printf \"$name_format\" \"$(expr \"$1\" + \"$start_number\")\"; }\n";
    script += "common=" + shellQuote(common) + "\n";
    script += "library=" + shellQuote(library) + "\n";
    script += "# POV-Ray's clock for each frame.\nclock_of() {\n  case $1 in\n";
    for (const FrameJob& job : jobs)
        script += "    " + std::to_string(job.frame) +
                  ") clock=" + exactNumber(job.time, "render.sh") + " ;;\n";
    script += "    *) clock=0 ;;\n  esac\n}\n";
    script += subframesFunction(jobs);
    return filledScript(povrayRenderShTemplate(), script);
}

std::string blenderRenderShell(const std::string& commandLine,
                               const std::vector<std::pair<std::string, int>>& averages) {
    if (averages.empty())
        return filledScript(blenderRenderShTemplate(), commandLine + "\n");
    std::string values = commandLine + " || exit 1\nfailed=0\n";
    for (const auto& [name, count] : averages)
        values += "average " + shellQuote(name) + " " + std::to_string(count) + " || failed=1\n";
    return filledScript(blenderRenderShTemplate(), values + "exit \"$failed\"\n");
}

}  // namespace flypath
