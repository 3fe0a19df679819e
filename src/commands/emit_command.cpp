#include "commands/emit_command.h"

#include <algorithm>
#include <ostream>
#include <set>
#include <system_error>

#include "blender/render_driver.h"
#include "commands/render_command.h"
#include "core/atomic_file.h"
#include "core/messages.h"
#include "core/quoting.h"
#include "export/blender_camera_script.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "pov/scene_dependencies.h"
#include "pov/scene_writer.h"
#include "render/blender/blender_backend.h"
#include "render/frame_spec.h"
#include "render/output_layout.h"
#include "render/povray/povray_jobs.h"
#include "render/render_scripts.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

void makeExecutable(const fs::path& script) {
    std::error_code ec;
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
    if (ec) {
        throw Error(ExitCode::IoError,
                    "cannot make '" + script.string() + "' executable: " + ec.message());
    }
}

// The Blender form of emit: the same files `render` would hand Blender, and a render.sh
// that runs them in one process from OUTDIR.
int emitForBlender(const EmitCommandOptions& options, const PreparedFrames& prepared,
                   std::ostream& out) {
    const fs::path& outDir = prepared.outDir;
    // Named as `render` names the frames (--start-number included).
    const FrameNaming naming = prepared.render.naming.value_or(FrameNaming{});
    const OutputLayout relative({}, naming);
    const OutputLayout layout(outDir, naming);
    const int width = prepared.render.width.value_or(prepared.path.width);
    const int height = prepared.render.height.value_or(prepared.path.height);
    const std::vector<FrameJob> jobs =
        blenderFrameJobs(prepared.path, prepared.poses, prepared.render);
    // Workbench has no motion blur: it writes a blurred frame's sub-frames, which render.sh
    // averages as `render` does.
    const bool accumulate = options.blender.engine == BlenderEngine::Workbench;
    std::vector<std::pair<std::string, int>> averages;
    std::string chunk;
    for (const FrameJob& job : jobs) {
        writeFileAtomically(layout.blenderPose(job.frame), job.sceneText);
        const fs::path image = relative.image(job.frame);
        chunk += std::to_string(job.frame) + "\t" + relative.blenderPose(job.frame).string() +
                 "\t" + image.string();
        if (accumulate && !job.subframeTimes.empty()) {
            const std::string name = image.stem().string();
            for (size_t i = 0; i < job.subframeTimes.size(); ++i)
                chunk +=
                    "\t" +
                    (image.parent_path() / (name + ".sub-" + std::to_string(i) + ".png")).string();
            averages.emplace_back(name, static_cast<int>(job.subframeTimes.size()));
        }
        chunk += "\n";
    }
    const fs::path chunkFile = relative.blenderChunk(jobs.front().frame, jobs.back().frame);
    writeFileAtomically(outDir / chunkFile, chunk);
    writeFileAtomically(layout.blenderDriver(), blender::blenderRenderScript());
    CameraExport camera;
    camera.path = &prepared.path;
    camera.poses = prepared.poses;
    camera.orientationName = std::string(toString(prepared.path.orientation));
    writeFileAtomically(outDir / "camera.py", blenderCameraScript(camera));

    // The command line `render` runs, with the program as given and paths relative to OUTDIR.
    BlenderChunkCommand command;
    command.threads = prepared.render.threadsPerProcess;
    command.blend = fs::absolute(prepared.path.blenderScene);
    command.driver = relative.blenderDriver();
    command.chunkFile = chunkFile;
    command.engine = options.blender.engine;
    command.samples = options.blender.samples;
    command.width = width;
    command.height = height;
    std::string line = shellQuote(options.blender.program);
    for (const std::string& word : blenderChunkArguments(command))
        line += " " + shellQuote(word);
    const fs::path script = outDir / "render.sh";
    writeFileAtomically(script, blenderRenderShell(line, averages));
    makeExecutable(script);
    out << "wrote " << jobs.size() << (jobs.size() == 1 ? " pose" : " poses") << " to "
        << layout.blenderDir().string() << ", " << (outDir / "camera.py").string() << " and "
        << script.string() << '\n';
    return 0;
}

}  // namespace

int runEmit(const EmitCommandOptions& options, std::ostream& out, std::ostream& err) {
    const PreparedFrames prepared =
        prepareFrames(options.pathFile, options.outDir, options.orientation, options.frames,
                      options.size, options.render, err);
    if (chooseRenderer(prepared.path, options.renderer) == Renderer::Blender) {
        // A .blend names the files it reads (images, linked libraries) by absolute paths or
        // relative to itself, and only Blender can rewrite them: a copy would still read the
        // originals, or nothing, on another machine.
        if (options.bundle) {
            throw Error(ExitCode::BadInput,
                        "--bundle copies POV-Ray scenes; a Blender scene (" +
                            prepared.path.blenderScene.string() +
                            ") cannot be bundled, since the files it reads are named inside the "
                            ".blend: emit without --bundle (render.sh reads the .blend where it "
                            "is), or render with `flypath farm slurm` on nodes that share its "
                            "folder");
        }
        return emitForBlender(options, prepared, out);
    }
    const RenderOptions& render = prepared.render;
    const RenderSetup setup = renderSetup(prepared.path, render);
    const std::vector<FrameJob> jobs = frameJobs(prepared.path, prepared.poses, render);
    const fs::path& outDir = prepared.outDir;
    const OutputLayout layout(outDir, render.naming.value_or(FrameNaming{}));

    // How povray reaches the scene's folder: the bundle's copy by relative
    // names, else the folder itself through an INI file (a +L option is split
    // at spaces, `'` and `$(`).
    std::string library;
    int copied = 0;
    if (options.bundle) {
        const std::vector<fs::path> libraryPaths = povrayLibraryPaths();
        const fs::path bundleRoot = fs::absolute(outDir).lexically_normal();
        for (const fs::path& file : sceneDependencies(setup.sceneFile, libraryPaths)) {
            const std::string name = portableDependencyName(file, setup.sceneFile, libraryPaths);
            const std::string prefix = "<library>/";
            const fs::path target =
                (name.rfind(prefix, 0) == 0
                     ? bundleRoot / kBundleLibraryDir / name.substr(prefix.size())
                     : bundleRoot / kBundleSceneDir / name)
                    .lexically_normal();
            const fs::path inside = target.lexically_relative(bundleRoot);
            if (inside.empty() || *inside.begin() == "..") {
                warn(err)
                    << file.string()
                    << " lies outside the scene's folder, too far up to copy into the bundle; "
                       "the bundle renders only where it is at the same place\n";
                continue;
            }
            writeFileAtomically(target, readWholeFile(file));
            ++copied;
        }
        library = std::string("+L") + kBundleSceneDir + " +L" + kBundleLibraryDir;
    } else {
        const fs::path folder = fs::absolute(setup.sceneFile).lexically_normal().parent_path();
        if (!povrayIniCanName(folder)) {
            throw Error(ExitCode::BadInput,
                        "the scene's folder '" + folder.string() +
                            "' cannot be named to POV-Ray in an INI file (non-ASCII or a '\"'): "
                            "use --bundle, which copies the scene into OUTDIR");
        }
        const fs::path ini = OutputLayout().povDir() / "library.ini";  // relative to OUTDIR
        writeFileAtomically(outDir / ini, povrayLibraryIniText(folder));
        library = ini.string();
    }

    std::set<fs::path> scenes;
    for (const FrameJob& job : jobs) {
        writeFileAtomically(layout.scene(job.frame), job.sceneText);
        scenes.insert(layout.scene(job.frame).filename());
    }
    // An earlier emit's frames that this one does not have would otherwise
    // stay and be rendered by render.sh.
    int removed = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(layout.povDir(), ec)) {
        const std::string file = entry.path().filename().string();
        if (file.rfind("frame_", 0) == 0 && entry.path().extension() == ".pov" &&
            !scenes.count(entry.path().filename())) {
            std::error_code removeError;
            if (fs::remove(entry.path(), removeError))
                ++removed;
        }
    }

    const fs::path script = outDir / "render.sh";
    writeFileAtomically(script, renderScript(setup, render, jobs, render.povray, library));
    makeExecutable(script);
    out << "wrote " << jobs.size() << (jobs.size() == 1 ? " scene" : " scenes") << " to "
        << layout.povDir().string() << " and " << script.string();
    if (options.bundle)
        out << ", and copied " << copied << (copied == 1 ? " scene file" : " scene files");
    if (removed > 0)
        out << "; removed " << removed << " scenes of frames no longer emitted";
    out << '\n';
    return 0;
}

}  // namespace flypath
