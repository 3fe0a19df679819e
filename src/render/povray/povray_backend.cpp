#include "render/povray/povray_backend.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/number_format.h"
#include "pov/scene_dependencies.h"
#include "render/content_hash.h"
#include "render/povray/povray_jobs.h"
#include "render/povray/povray_library.h"
#include "render/povray/povray_motion_blur.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// POV-Ray names files relative to its working directory (OUTDIR): make
/// them usable from where the user is.
std::vector<std::string> errorLinesFromLog(const std::string& log, const fs::path& outDir) {
    std::vector<std::string> lines = povrayErrorLines(log);
    const std::string relative = "File '" + OutputLayout().povDir().string() + "/";
    const std::string absolute = "File '" + OutputLayout(outDir).povDir().string() + "/";
    for (std::string& line : lines) {
        const size_t at = line.find(relative);
        if (at != std::string::npos)
            line.replace(at, relative.size(), absolute);
    }
    return lines;
}

/// What every frame's image options share (povrayPictureOptions), made once: the whole
/// frameCommand a frame (its file names, the scene folder made absolute) cost 60 % of
/// each frame's hash (issue 22).
std::vector<std::string> pictureOptionsOf(const RenderSetup& setup, const RenderOptions& options) {
    PovrayFrameCommand command;
    command.width = setup.width;
    command.height = setup.height;
    command.quality = options.quality;
    return povrayPictureOptions(command);
}

FrameJob jobOf(const ChunkFrame& frame) {
    return {frame.frame, frame.time, {}};
}

/// A run's PovrayLibrary behind the seam.
class PovrayRun : public BackendRun {
  public:
    PovrayRun(const OutputLayout& layout, const fs::path& folder) : library_(layout, folder) {}
    std::string userFacingLog(std::string log) const override {
        return library_.withRealFolder(std::move(log));
    }
    const PovrayLibrary& library() const { return library_; }

  private:
    PovrayLibrary library_;
};

}  // namespace

PovrayBackend::PovrayBackend(RenderSetup setup, RenderOptions options)
    : setup_(std::move(setup)),
      options_(std::move(options)),
      executable_(requirePovray(options_.povray)),
      identity_(executable_),
      pictureOptions_(pictureOptionsOf(setup_, options_)) {
    const std::vector<fs::path> library = povrayLibraryPaths();
    for (const fs::path& file : sceneDependencies(setup_.sceneFile, library)) {
        // Read when the hash is first asked for; a file that cannot be read
        // (or is a FIFO, a device) is an error now, before anything renders.
        FileProblem problem;
        if (!openRegularFile(file, problem).valid())
            throw Error(ExitCode::IoError, "'" + file.string() + "' " + problem.reason);
        dependencies_.push_back({file, portableDependencyName(file, setup_.sceneFile, library)});
    }
}

const std::string& PovrayBackend::invariantHash() const {
    std::call_once(invariantOnce_, [this] {
        ContentHash hash;
        hash.addField("flypath-render-2");
        hash.addField(identity_.get());
        // By content and portable name: the same inputs at another mount point hash alike.
        for (const auto& [file, name] : dependencies_) {
            hash.addField(name);
            hash.addFileField(file);
        }
        invariantHash_ = hash.hex();
    });
    return invariantHash_;
}

void PovrayBackend::forEachImageOption(const FrameJob& job,
                                       const std::function<void(std::string_view)>& add) const {
    for (const std::string& option : pictureOptions_)
        add(option);
    add(povrayClockOption(job.time));
    if (!job.subframeTimes.empty()) {  // absent for a sharp frame: its hash is unchanged
        add("motion-blur " + std::to_string(job.subframeTimes.size()));
        for (const double t : job.subframeTimes)
            add(exactText(t));
    }
}

bool PovrayBackend::canExtendChunk(const std::vector<const FrameJob*>& run,
                                   const FrameJob& next) const {
    if (!run.front()->subframeTimes.empty() || !next.subframeTimes.empty())
        return subframesExtendChunk(run, next);
    if (run.size() < 2)
        return true;  // two frames set the step
    const double step = run[1]->time - run[0]->time;
    const double gap = next.time - run.back()->time;
    // POV-Ray's clock is single precision: a progression to 1e-9 is exact there.
    return std::fabs(gap - step) <= 1e-9 * std::max(1.0, std::fabs(next.time));
}

std::string chunkDriverText(const ChunkRequest& chunk) {
    std::string text =
        "// flypath: " + std::to_string(chunk.frames.size()) +
        " frames in one povray process (+KFI/+KFF); each frame's own scene, by frame_number.\n"
        "#version 3.7;\n#switch (frame_number)\n";
    for (size_t k = 0; k < chunk.frames.size(); ++k) {
        text += "#case (" + std::to_string(k) + ") #include \"" +
                chunk.frames[k].scene.generic_string() + "\" #break\n";
    }
    text += "#end\n";
    return text;
}

std::unique_ptr<BackendRun> PovrayBackend::beginRun(const OutputLayout& layout) const {
    return std::make_unique<PovrayRun>(layout, sceneFolder(setup_));
}

ChunkLaunch PovrayBackend::launch(const ChunkRequest& chunk) const {
    const OutputLayout relative({}, chunk.naming);  // povray runs in OUTDIR
    const OutputLayout layout(chunk.outDir, chunk.naming);
    const ChunkFrame& first = chunk.frames.front();
    PovrayFrameCommand command = frameCommand(setup_, options_, jobOf(first));
    command.threads = std::max(1, chunk.threads);
    if (chunk.run)  // without one (a test), +L names the folder
        command.libraryIni = static_cast<const PovrayRun*>(chunk.run)->library().iniFile();
    if (!first.subframeTimes.empty())
        return blurredChunkLaunch(chunk, command, executable_);
    ChunkLaunch launch;
    launch.process.argv.push_back(executable_.string());
    if (chunk.frames.size() == 1) {
        command.outputFile = relative.imageTemporary(first.frame);
        for (std::string& arg : povrayArguments(command))
            launch.process.argv.push_back(std::move(arg));
        launch.images.push_back(layout.imageTemporary(first.frame));
        return launch;
    }

    const ChunkFrame& last = chunk.frames.back();
    writeFileAtomically(layout.chunkScene(first.frame, last.frame), chunkDriverText(chunk));
    const size_t count = chunk.frames.size();
    command.sceneFile = relative.chunkScene(first.frame, last.frame);
    command.outputFile = relative.chunkImageTemporary(first.frame, last.frame);
    for (std::string& arg : povrayArguments(command)) {
        if (arg.rfind("+K", 0) == 0) {  // the clock of every frame instead of one
            arg = "+KFI0";
            launch.process.argv.push_back(std::move(arg));
            launch.process.argv.push_back("+KFF" + std::to_string(count - 1));
            launch.process.argv.push_back("+KI" + exactText(first.time));
            launch.process.argv.push_back("+KF" + exactText(last.time));
            continue;
        }
        launch.process.argv.push_back(std::move(arg));
    }
    // POV-Ray numbers its images before the extension, padded to the digits
    // of the final frame number.
    const fs::path base = layout.chunkImageTemporary(first.frame, last.frame);
    const size_t digits = std::to_string(count - 1).size();
    for (size_t k = 0; k < count; ++k) {
        std::string index = std::to_string(k);
        index.insert(0, digits - index.size(), '0');
        launch.images.push_back(base.parent_path() /
                                (base.stem().string() + index + base.extension().string()));
    }
    return launch;
}

FailureDiagnosis PovrayBackend::diagnose(const std::string& log, const fs::path& outDir) const {
    FailureDiagnosis diagnosis;
    diagnosis.errorLines = errorLinesFromLog(log, outDir);
    diagnosis.refusal = povrayIoRefusal(log);
    diagnosis.blamesScene = povrayBlamesScene(log);
    return diagnosis;
}

}  // namespace flypath
