#include "commands/farm_command.h"

#include <algorithm>
#include <ostream>
#include <system_error>

#include "commands/render_command.h"
#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/error.h"
#include "core/messages.h"
#include "core/number_format.h"
#include "core/quoting.h"
#include "render/frame_spec.h"
#include "render/povray/povray_jobs.h"
#include "render/render_options.h"
#include "render/render_scripts.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// A value that goes into an `#SBATCH` line as is: Slurm does not unquote
/// those lines as sh would, so spaces and quotes are refused.
void requireSbatchWord(const std::string& flag, const std::string& value) {
    const bool control = std::any_of(value.begin(), value.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f;
    });
    if (control || value.find_first_of(" '\"\\$`") != std::string::npos) {
        throw Error(ExitCode::BadInput, flag + " " + commentName(value) +
                                            " holds a space, quote, '$' or control character");
    }
}

void writeScript(const fs::path& file, const std::string& text) {
    writeFileAtomically(file, text);
    std::error_code ec;
    fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
    if (ec)
        throw Error(ExitCode::IoError, "cannot make '" + file.string() + "' executable");
}

/// `flypath render`'s arguments for one task, after the chunk options: those that change
/// pixels, the renderer's among them.
std::string renderArguments(const FarmCommandOptions& o, const fs::path& outDir,
                            Renderer renderer) {
    const FarmSettings& s = o.settings;
    std::string args = shellQuote(s.pathFile.string()) + " -o " + shellQuote(outDir.string()) +
                       " --chunk-size " + std::to_string(s.chunkSize) +
                       " --no-assemble --progress lines";
    if (s.orientation)
        args += " --orientation " + std::string(orientationModeNames().nameOf(*s.orientation));
    if (!s.frames.empty())
        args += " --frames " + shellQuote(s.frames);
    if (!s.size.empty())
        args += " --size " + shellQuote(s.size);
    args += " --quality " + std::string(renderQualityNames().nameOf(s.quality));
    args += " --threads " + std::to_string(o.threadsPerProcess);
    args += " --timeout " + exactNumber(o.frameTimeoutSeconds, "a Slurm script");
    if (s.renderer)
        args += " --renderer " + std::string(rendererNames().nameOf(*s.renderer));
    if (renderer == Renderer::Blender) {
        args += " --blender " + shellQuote(s.blender.program);
        args += " --engine " + std::string(blenderEngineNames().nameOf(s.blender.engine));
        args += " --samples " + std::to_string(s.blender.samples);
    } else {
        args += " --povray " + shellQuote(s.povray);
    }
    if (o.lockFreeManifest)
        args += " --lock-free-manifest";
    return args;
}

/// The renderer's program, for `flypath status`: it runs only programs its own command
/// line names, never one farm/render.yaml (a file in a shared OUTDIR) names.
std::string statusProgramArgument(const FarmCommandOptions& o, Renderer renderer) {
    return renderer == Renderer::Blender ? " --blender " + shellQuote(o.settings.blender.program)
                                         : " --povray " + shellQuote(o.settings.povray);
}

// -j as flypath render chooses it per core: POV-Ray idles while it polls, Blender keeps
// its CPU busy (render/blender/blender_backend.h).
int processesPerCpu(Renderer renderer) {
    return renderer == Renderer::Blender ? 1 : kDefaultProcessesPerCore;
}

/// What each array task runs, `$cpus` being the CPUs Slurm gave it.
std::string taskCommand(const FarmCommandOptions& o, const fs::path& outDir, Renderer renderer) {
    return shellQuote(o.flypath.string()) + " render " + renderArguments(o, outDir, renderer) +
           " -j \"$((cpus * " + std::to_string(processesPerCpu(renderer)) + "))\"";
}

std::string renderSbatch(const FarmCommandOptions& o, const fs::path& outDir, int chunks,
                         Renderer renderer) {
    std::string text =
        "#!/bin/bash\n"
        "# Written by flypath farm slurm: one array task per chunk of " +
        std::to_string(o.settings.chunkSize) +
        " frames. Task K renders the K-th chunk (--chunk-index defaults to\n"
        "# SLURM_ARRAY_TASK_ID). submit.sh and resubmit.sh submit it from OUTDIR, so that the\n"
        "# logs go to OUTDIR/farm/logs/render-JOB_TASK.log.\n"
        "#SBATCH --job-name=flypath-render\n"
        "#SBATCH --array=0-" +
        std::to_string(chunks - 1) + (o.maxRunning ? "%" + std::to_string(*o.maxRunning) : "") +
        "\n"
        "#SBATCH --requeue\n"
        "#SBATCH --output=farm/logs/render-%A_%a.log\n";
    if (o.cpusPerTask)
        text += "#SBATCH --cpus-per-task=" + std::to_string(*o.cpusPerTask) + "\n";
    if (!o.partition.empty())
        text += "#SBATCH --partition=" + o.partition + "\n";
    if (!o.time.empty())
        text += "#SBATCH --time=" + o.time + "\n";
    text +=
        "set -u\n"
        "# -j from the CPUs Slurm gave the task: " +
        std::to_string(processesPerCpu(renderer)) + " " +
        std::string(renderer == Renderer::Blender ? "Blender" : "povray") +
        (processesPerCpu(renderer) == 1 ? " process" : " processes") +
        " per CPU, as flypath render does per core.\n"
        "cpus=${SLURM_CPUS_PER_TASK:-1}\n"
        "exec " +
        taskCommand(o, outDir, renderer) + "\n";
    return text;
}

std::string assembleSbatch(const FarmCommandOptions& o, const fs::path& outDir, Renderer renderer,
                           double fps, double startTime) {
    const std::string flypath = shellQuote(o.flypath.string());
    const std::string dir = shellQuote(outDir.string());
    std::string text =
        "#!/bin/bash\n"
        "# Written by flypath farm slurm: once every frame is done, the GIF, MP4 and contact\n"
        "# sheet at the path's fps. submit.sh runs it after the render array (afterok).\n"
        "#SBATCH --job-name=flypath-assemble\n"
        "#SBATCH --output=farm/logs/assemble-%j.log\n";
    if (!o.partition.empty())
        text += "#SBATCH --partition=" + o.partition + "\n";
    text += "set -u\n" + flypath + " status " + dir + statusProgramArgument(o, renderer) +
            " || { echo \"flypath farm: not every frame is done (above); not assembling\" >&2; "
            "exit 1; }\n"
            "exec " +
            flypath + " assemble " + dir + " --fps " + exactNumber(fps, "a Slurm script") +
            " --start-time " + exactNumber(startTime, "a Slurm script") + "\n";
    return text;
}

/// submit.sh: render/scripts/farm_submit.sh.
std::string submitScript(int chunks) {
    return filledScript(farmSubmitShTemplate(),
                        "# The render array's chunks: 0-" + std::to_string(chunks - 1) + ".\n");
}

/// resubmit.sh: render/scripts/farm_resubmit.sh, with the status command that finds the
/// incomplete chunks and the array's limit of running tasks.
std::string resubmitScript(const FarmCommandOptions& o, const fs::path& outDir, Renderer renderer) {
    return filledScript(
        farmResubmitShTemplate(),
        "incomplete_chunks() { " + shellQuote(o.flypath.string()) + " status " +
            shellQuote(outDir.string()) + statusProgramArgument(o, renderer) +
            " --incomplete-chunks; }\n"
            "array_limit=" +
            shellQuote(o.maxRunning ? "%" + std::to_string(*o.maxRunning) : std::string()) + "\n");
}

}  // namespace

int runFarmSlurm(const FarmCommandOptions& options, std::ostream& out, std::ostream& err) {
    if (!options.partition.empty())
        requireSbatchWord("--partition", options.partition);
    if (!options.time.empty())
        requireSbatchWord("--time", options.time);
    FarmCommandOptions o = options;
    o.settings.pathFile = fs::absolute(o.settings.pathFile).lexically_normal();
    for (std::string* program : {&o.settings.povray, &o.settings.blender.program}) {
        if (program->find('/') != std::string::npos)  // a path, not a name on PATH
            *program = fs::absolute(*program).lexically_normal().string();
    }
    RenderOptions render;
    render.quality = o.settings.quality;
    std::ostream discarded(nullptr);  // no buffer: writes nothing
    std::ostream& notes = o.quiet ? discarded : err;
    const PreparedFrames prepared =
        prepareFrames(o.settings.pathFile, o.outDir, o.settings.orientation, o.settings.frames,
                      o.settings.size, render, notes);
    // A path without the chosen renderer's scene is refused here.
    const Renderer renderer = chooseRenderer(prepared.path, o.settings.renderer);
    if (renderer == Renderer::Povray)
        renderSetup(prepared.path, prepared.render);
    const fs::path outDir = fs::absolute(prepared.outDir).lexically_normal();
    const std::size_t selected =
        prepared.render.frames.empty() ? prepared.poses.size() : prepared.render.frames.size();
    const int chunks = chunkCount(selected, o.settings.chunkSize);

    const fs::path dir = farmDir(outDir);
    std::error_code ec;
    fs::create_directories(dir / "logs", ec);
    if (ec) {
        throw Error(ExitCode::IoError,
                    "cannot create '" + (dir / "logs").string() + "': " + ec.message());
    }
    if (o.verbose) {
        say(err) << "farm: " << selected << " frames of " << o.settings.pathFile.string()
                 << " rendered with " << rendererNames().nameOf(renderer) << " over "
                 << (renderer == Renderer::Blender ? prepared.path.blenderScene
                                                   : prepared.path.scene)
                        .string()
                 << ", chunks 0-" << chunks - 1 << " of " << o.settings.chunkSize << '\n';
    }
    const auto write = [&](const std::string& name, const std::string& text,
                           const std::string& what) {
        writeScript(dir / name, text);
        if (o.verbose)
            say(err) << "farm: wrote " << (dir / name).string() << ": " << what << '\n';
    };
    writeFarmSettings(outDir, o.settings);
    if (o.verbose) {
        say(err) << "farm: wrote " << farmSettingsFile(outDir).string()
                 << ": the settings flypath status checks the frames against\n";
    }
    write("render.sbatch", renderSbatch(o, outDir, chunks, renderer),
          "the job array, whose tasks run " + taskCommand(o, outDir, renderer));
    write("assemble.sbatch",
          assembleSbatch(o, outDir, renderer, prepared.path.fps, prepared.path.keys.front().time),
          "status, then assemble at " + exactNumber(prepared.path.fps, "a message") + " fps");
    write("submit.sh", submitScript(chunks), "submits the array, then assemble after it");
    write("resubmit.sh", resubmitScript(o, outDir, renderer),
          "submits the chunks status finds incomplete, then assemble");
    if (!o.quiet) {
        out << "wrote " << dir.string() << ": " << selected << " frames in " << chunks
            << (chunks == 1 ? " chunk" : " chunks") << " of " << o.settings.chunkSize
            << " (render.sbatch, assemble.sbatch, submit.sh, resubmit.sh)\n";
    }
    if (!o.submit)
        return 0;
    if (o.verbose)
        say(err) << "farm: running " << (dir / "submit.sh").string() << '\n';

    ChildProcess::Spec spec;
    spec.argv = {"/bin/sh", (dir / "submit.sh").string()};
    spec.outputFile = dir / "submit.log";
    ChildProcess submit(spec);
    submit.wait();
    const std::string log = tryReadWholeFile(spec.outputFile).value_or("");
    out << log;
    if (!submit.status().ok()) {
        say(err) << "submit.sh " << submit.status().describe()
                 << " (its output: " << spec.outputFile.string() << ")\n";
        return static_cast<int>(ExitCode::IoError);
    }
    return 0;
}

}  // namespace flypath
