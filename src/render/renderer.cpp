#include "render/renderer.h"

#include <algorithm>

#include "core/error.h"
#include "core/quoting.h"
#include "core/usable_cpus.h"
#include "render/output_layout.h"
#include "render/povray/povray_backend.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

// Blender is handed OUTDIR's files by absolute names: it reads a backslash in them as a
// folder separator (frames would land outside OUTDIR, another .blend would open), and the
// chunk list is lines of tab-separated names (docs/rendering.md, "Hostile names").
void requireBlenderCanBeHanded(const fs::path& outDir, const fs::path& blend) {
    const std::string dir = fs::absolute(outDir).string();
    const bool control = std::any_of(dir.begin(), dir.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f;
    });
    if (control || dir.find('\\') != std::string::npos) {
        throw Error(ExitCode::BadInput,
                    "OUTDIR " + pythonString(dir) +
                        " holds a backslash or a control character, which Blender cannot be "
                        "handed: render into another folder");
    }
    const std::string scene = fs::absolute(blend).string();
    if (scene.find('\\') != std::string::npos) {
        throw Error(ExitCode::BadInput, "the .blend's path " + pythonString(scene) +
                                            " holds a backslash, which Blender reads as a "
                                            "folder separator");
    }
}

}  // namespace

const EnumNames<Renderer>& rendererNames() {
    static const EnumNames<Renderer> names{{Renderer::Povray, "povray"},
                                           {Renderer::Blender, "blender"}};
    return names;
}

Renderer chooseRenderer(const CameraPath& path, const std::optional<Renderer>& requested) {
    if (requested == Renderer::Blender && path.blenderScene.empty()) {
        throw Error(ExitCode::BadInput,
                    "--renderer blender: the path names no Blender scene (scene: FILE.blend, or "
                    "scene: {povray: FILE.pov, blender: FILE.blend})");
    }
    if (requested == Renderer::Povray && path.scene.empty() && !path.blenderScene.empty()) {
        throw Error(ExitCode::BadInput,
                    "--renderer povray: the path names only a Blender scene (scene: {povray: "
                    "FILE.pov, blender: FILE.blend} names both)");
    }
    if (requested)
        return *requested;
    return path.scene.empty() && !path.blenderScene.empty() ? Renderer::Blender : Renderer::Povray;
}

std::shared_ptr<const RenderBackend> makeBackend(const RendererChoice& choice,
                                                 const RenderSetup& setup,
                                                 const RenderOptions& options,
                                                 const fs::path& outDir) {
    switch (choice.renderer) {
        case Renderer::Povray:
            // A missing scene is bad input whether povray is installed or not.
            checkRenderSetup(setup);
            return std::make_shared<PovrayBackend>(setup, options);
        case Renderer::Blender:
            requireBlenderCanBeHanded(outDir, setup.sceneFile);
            return std::make_shared<BlenderBackend>(setup.sceneFile, setup.width, setup.height,
                                                    choice.blender,
                                                    OutputLayout(outDir).blenderIdentityCache());
    }
    throw InternalError("makeBackend: a Renderer without a backend");
}

RenderSetup rendererSetup(Renderer renderer, const CameraPath& path, const RenderOptions& options) {
    if (renderer == Renderer::Povray)
        return renderSetup(path, options);
    return {path.blenderScene, options.width.value_or(path.width),
            options.height.value_or(path.height)};
}

RenderRunner makeRunner(const RendererChoice& choice, const CameraPath& path, RenderOptions options,
                        const fs::path& outDir) {
    if (choice.renderer == Renderer::Blender && options.jobs == 0)
        options.jobs = usableCpuCount();
    const RenderSetup setup = rendererSetup(choice.renderer, path, options);
    auto backend = makeBackend(choice, setup, options, outDir);
    return RenderRunner(setup, std::move(options), std::move(backend));
}

RenderRunner povrayRunner(const RenderSetup& setup, const RenderOptions& options) {
    return RenderRunner(setup, options, makeBackend({Renderer::Povray}, setup, options, {}));
}

std::vector<FrameJob> rendererFrameJobs(Renderer renderer, const CameraPath& path,
                                        const std::vector<Pose>& poses,
                                        const RenderOptions& options) {
    return renderer == Renderer::Blender ? blenderFrameJobs(path, poses, options)
                                         : frameJobs(path, poses, options);
}

FrameJobMaker rendererJobMaker(Renderer renderer, const CameraPath& path,
                               const RenderOptions& options) {
    return renderer == Renderer::Blender ? blenderJobMaker(path) : povrayJobMaker(path, options);
}

RenderReport renderPath(const RendererChoice& choice, const CameraPath& path,
                        const std::vector<Pose>& poses, const fs::path& outDir,
                        const RenderOptions& options, std::ostream& out, std::ostream& err) {
    const RenderRunner runner = makeRunner(choice, path, options, outDir);
    return runner.run(rendererFrameJobs(choice.renderer, path, poses, runner.options()), outDir,
                      out, err);
}

}  // namespace flypath
