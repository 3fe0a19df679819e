#include "render/blender/blender_backend.h"

#include <sys/stat.h>
#include <algorithm>
#include <set>
#include <system_error>

#include "blender/blender_tool.h"
#include "blender/render_driver.h"
#include "core/atomic_file.h"
#include "core/check.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/number_format.h"
#include "pov/scene_dependencies.h"
#include "render/content_hash.h"
#include "render/frame_jobs.h"

namespace flypath {

namespace fs = std::filesystem;

const EnumNames<BlenderEngine>& blenderEngineNames() {
    static const EnumNames<BlenderEngine> names{{BlenderEngine::Workbench, "workbench"},
                                                {BlenderEngine::Eevee, "eevee"},
                                                {BlenderEngine::Cycles, "cycles"}};
    return names;
}

std::vector<fs::path> blendDependencies(const fs::path& blend) {
    std::vector<fs::path> files{blend};
    std::set<fs::path> seen{blend};
    const fs::path folder = blend.parent_path();
    // A path is stored as a NUL-terminated string: look at every run of printable
    // bytes starting with '/' and ending at a NUL. Scanned in pieces (a .blend may be
    // gigabytes): `run` is the printable run so far, given up past kMaxPath bytes.
    constexpr std::size_t kMaxPath = 4096;
    std::string run;
    bool runTooLong = false;
    std::uintmax_t offset = 0;
    bool compressed = false;
    const auto endRun = [&](bool atNul) {
        if (atNul && !runTooLong && run.size() >= 4 && run[0] == '/') {
            const fs::path file = run.rfind("//", 0) == 0
                                      ? (folder / run.substr(2)).lexically_normal()
                                      : fs::path(run);
            std::error_code ec;
            if (fs::is_regular_file(file, ec) && seen.insert(file).second)
                files.push_back(file);
        }
        run.clear();
        runTooLong = false;
    };
    FileProblem problem;
    const bool read = readRegularFileInPieces(
        blend, nullptr,
        [&](std::string_view piece) {
            if (offset == 0 && piece.compare(0, 7, "BLENDER") != 0)
                compressed = true;  // compressed (zstd, gzip): nothing to scan
            offset += piece.size();
            if (compressed)
                return;
            for (const char c : piece) {
                if (c >= 0x20 && c < 0x7f) {
                    if (run.size() < kMaxPath)
                        run += c;
                    else
                        runTooLong = true;
                } else if (!run.empty() || runTooLong) {
                    endRun(c == '\0');
                }
            }
        },
        problem);
    if (!read)
        throw Error(ExitCode::IoError, "'" + blend.string() + "' " + problem.reason);
    return files;
}

namespace {

constexpr std::uintmax_t kMaxIdentityCacheBytes = 64 * 1024;

/// The cache's key: what identifies an executable cheaply on this machine.
std::string executableKey(const fs::path& executable) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(executable, ec);
    const fs::path file = ec ? executable : canonical;
    struct stat info {};
    if (::stat(file.c_str(), &info) != 0)
        return {};
    return "path " + file.string() + "\nsize " + std::to_string(info.st_size) + "\nmtime " +
           std::to_string(info.st_mtim.tv_sec) + "." + std::to_string(info.st_mtim.tv_nsec) + "\n";
}

}  // namespace

std::string blenderIdentity(const fs::path& blender, const fs::path& cache) {
    const std::string key = executableKey(blender);
    // The cache holds the key's lines, then the identity's.
    if (!key.empty()) {
        // A file in OUTDIR: a few lines, never a FIFO or device waited on.
        const std::string cached = tryReadWholeFile(cache, kMaxIdentityCacheBytes).value_or("");
        if (cached.size() > key.size() && cached.compare(0, key.size(), key) == 0)
            return cached.substr(key.size());
    }
    std::error_code ec;
    fs::create_directories(cache.parent_path(), ec);
    const std::string identity = blender::blenderVersionLine(blender, temporaryFileFor(cache)) +
                                 "\ncontent " +
                                 fileContentHash(blender).value_or(ContentHash().hex());
    if (!key.empty()) {
        try {
            writeFileAtomically(cache, key + identity);
        } catch (const Error&) {
            // Not cached: the next run computes it again; this run's frames fail or not
            // on their own.
        }
    }
    return identity;
}

std::vector<std::string> blenderChunkArguments(const BlenderChunkCommand& command) {
    return {"-b",
            "-t",
            std::to_string(std::max(1, command.threads)),
            "--factory-startup",
            "-Y",
            command.blend.string(),
            "--python",
            command.driver.string(),
            "--",
            command.chunkFile.string(),
            std::string(blenderEngineNames().nameOf(command.engine)),
            std::to_string(command.samples),
            std::to_string(command.width),
            std::to_string(command.height)};
}

BlenderBackend::BlenderBackend(fs::path blend, int width, int height, BlenderRenderOptions options,
                               const fs::path& identityCache)
    : blend_(fs::absolute(std::move(blend))),
      width_(width),
      height_(height),
      options_(std::move(options)),
      blender_(blender::findBlender(options_.program)) {
    ContentHash hash;
    hash.addField("flypath-blender-2");
    hash.addField(blenderIdentity(blender_, identityCache));
    // By content and portable name (as POV-Ray's scenes): the same files at another mount
    // point hash alike.
    for (const fs::path& file : blendDependencies(blend_)) {
        hash.addField(portableDependencyName(file, blend_, {}));
        hash.addFileField(file);
    }
    invariantHash_ = hash.hex();
    sharedOptions_ = {"engine=" + std::string(blenderEngineNames().nameOf(options_.engine)),
                      "size=" + std::to_string(width_) + "x" + std::to_string(height_)};
    // Workbench keeps the scene's own antialiasing: --samples does not change its pixels.
    if (options_.engine != BlenderEngine::Workbench)
        sharedOptions_.push_back("samples=" + std::to_string(options_.samples));
}

void BlenderBackend::forEachImageOption(const FrameJob& job,
                                        const std::function<void(std::string_view)>& add) const {
    for (const std::string& option : sharedOptions_)
        add(option);
    // The pose file holds the shutter and the keys; the times as POV-Ray's frames hash them
    // (absent for a sharp frame: its hash is unchanged).
    if (!job.subframeTimes.empty()) {
        add("motion-blur " + std::to_string(job.subframeTimes.size()));
        for (const double t : job.subframeTimes)
            add(exactNumber(t, "a frame's hash"));
    }
}

ChunkLaunch BlenderBackend::launch(const ChunkRequest& chunk) const {
    const OutputLayout layout(fs::absolute(chunk.outDir), chunk.naming);
    writeFileAtomically(layout.blenderDriver(), blender::blenderRenderScript());
    ChunkLaunch launch;
    std::string list;
    const int first = chunk.frames.front().frame;
    const int last = chunk.frames.back().frame;
    // Workbench has no motion blur: it writes a blurred frame's sub-frames, which the runner
    // averages (render_backend.h), named as POV-Ray's chunk images are (output_layout.h).
    const bool accumulate =
        options_.engine == BlenderEngine::Workbench && !chunk.frames.front().subframeTimes.empty();
    const fs::path base = layout.chunkImageTemporary(first, last);
    size_t index = 0;
    for (const ChunkFrame& frame : chunk.frames) {
        const fs::path image = layout.imageTemporary(frame.frame);
        list += std::to_string(frame.frame) + "\t" + layout.blenderPose(frame.frame).string() +
                "\t" + image.string();
        launch.images.push_back(image);
        if (accumulate) {
            FLYPATH_CHECK(!frame.subframeTimes.empty(),
                          "a sharp frame in a chunk of motion-blurred frames");
            std::vector<fs::path> subframes;
            for (size_t i = 0; i < frame.subframeTimes.size(); ++i, ++index) {
                subframes.push_back(base.parent_path() /
                                    (base.stem().string() + std::to_string(index) + ".png"));
                list += "\t" + subframes.back().string();
            }
            launch.subframeImages.push_back(std::move(subframes));
        }
        list += "\n";
    }
    const fs::path chunkFile = layout.blenderChunk(first, last);
    writeFileAtomically(chunkFile, list);
    BlenderChunkCommand command;
    command.threads = chunk.threads;
    command.blend = blend_;
    command.driver = layout.blenderDriver();
    command.chunkFile = chunkFile;
    command.engine = options_.engine;
    command.samples = options_.samples;
    command.width = width_;
    command.height = height_;
    launch.process.argv = {blender_.string()};
    for (std::string& argument : blenderChunkArguments(command))
        launch.process.argv.push_back(std::move(argument));
    return launch;
}

FailureDiagnosis diagnoseBlenderLog(const std::string& log) {
    FailureDiagnosis diagnosis;
    std::size_t start = 0;
    while (start < log.size() && diagnosis.errorLines.size() < 5) {
        std::size_t end = log.find('\n', start);
        if (end == std::string::npos)
            end = log.size();
        const std::string line = log.substr(start, end - start);
        start = end + 1;
        // Headless Blender reports EGL trouble and then renders: not the failure.
        if (line.find("EGL") != std::string::npos)
            continue;
        if (line.find("Error") != std::string::npos || line.find("error:") != std::string::npos ||
            line.find("Traceback") != std::string::npos)
            diagnosis.errorLines.push_back(line);
        if (line.find("Failed to read blend file") != std::string::npos ||
            line.find("Cannot read file") != std::string::npos ||
            line.find("not a blend file") != std::string::npos)
            diagnosis.blamesScene = true;
    }
    return diagnosis;
}

FailureDiagnosis BlenderBackend::diagnose(const std::string& log, const fs::path&) const {
    return diagnoseBlenderLog(log);
}

FrameJobMaker blenderJobMaker(const CameraPath& path) {
    return [fps = path.fps, shutter = path.shutter](const Pose& pose, FrameJob& job) {
        setJobTimes(job, pose);
        job.sceneText = blender::blenderFrameText(pose, fps, shutter);
    };
}

std::vector<FrameJob> blenderFrameJobs(const CameraPath& path, const std::vector<Pose>& poses,
                                       const RenderOptions& options) {
    return makeFrameJobs(selectedPoses(poses, options), blenderJobMaker(path));
}

}  // namespace flypath
