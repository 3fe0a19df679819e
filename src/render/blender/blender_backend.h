#pragma once
/// Blender 3.4 behind the render backend seam (render/render_backend.h): a path whose
/// scene is a .blend renders as `flypath render` renders any path (docs/blender.md, "Rendering
/// `.blend` scenes").
///
/// Each frame's "scene file" is its pose, OUTDIR/blender/frame_NNNN.py
/// (blender/render_driver.h's blenderFrameText), which the runner writes and hashes. A
/// chunk is any run of frames: one process `blender -b -t THREADS --factory-startup -Y
/// SCENE.blend --python blender/render_frames.py -- blender/chunk_FFFF-LLLL.txt ENGINE
/// SAMPLES W H` puts the camera `flypath_camera` at each pose in turn and writes each image
/// to the temporary the chunk file names, closing it before the next frame starts.
///
/// The invariant hash covers Blender's identity (blenderIdentity: its version line and its
/// executable's content, as POV-Ray's), the .blend's bytes and the files it references
/// (by content and portableDependencyName, so that a copy at another mount hashes alike),
/// found by scanning those bytes for Blender-relative paths (`//...`) and absolute ones that
/// name existing files (an image, a linked library). A .blend saved compressed (zstd)
/// cannot be scanned: only its own bytes count then. Re-saving a .blend changes its bytes
/// (Blender stores the save time and UI state), so it re-renders every frame even when
/// nothing visible changed. The per-frame options are the engine, the size and (EEVEE,
/// Cycles) the samples; a blurred frame's also `motion-blur N` and its sub-frame times.
///
/// Motion blur (docs/blender.md, "Motion blur"): Cycles and EEVEE blur in the engine, the
/// camera keyed at the sub-frame times the pose file lists; Workbench, which cannot, renders
/// a blurred frame's sub-frames (ChunkLaunch::subframeImages, named as POV-Ray's chunk
/// images) and the runner averages them.
///
/// Costs (processCosts): about 3.4 s of wall time and 1 CPU-s before the first frame,
/// measured here, so the runner chunks by frames / processes from the start.

#include <filesystem>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "render/render_backend.h"
#include "render/render_options.h"

namespace flypath {

enum class BlenderEngine { Workbench, Eevee, Cycles };
/// "workbench", "eevee", "cycles".
const EnumNames<BlenderEngine>& blenderEngineNames();

struct BlenderRenderOptions {
    std::string program = "blender";
    BlenderEngine engine = BlenderEngine::Workbench;
    int samples = 16;  ///< EEVEE's and Cycles' render samples (Workbench keeps the scene's)
};

/// Blender's identity in the frame hash, portable as POV-Ray's (render/povray/povray.h): the
/// line `BLENDER --version` prints and the content hash of the executable BLENDER resolves
/// to, so that the same Blender at another path or with another mtime renders nothing
/// again. Measured here: --version takes 1.3-2.4 s of wall time and hashing Debian's
/// 89 MB executable about 0.2 s, so the result is cached in `cache` (OUTDIR's
/// blender/identity.txt), keyed by the executable's canonical path, size and modification
/// time. A wrapper script as the executable is identified by its own bytes and the version
/// it reports (while the script is unchanged, the cache keeps that version).
std::string blenderIdentity(const std::filesystem::path& blender,
                            const std::filesystem::path& cache);

/// The files a .blend reads, as far as its bytes show them (see above): the .blend
/// itself first, then each referenced existing file once, in order of appearance.
std::vector<std::filesystem::path> blendDependencies(const std::filesystem::path& blend);

/// What determines the command line of one Blender process rendering a run of frames.
struct BlenderChunkCommand {
    int threads = 1;                  ///< -t; below 1 is 1 (Blender's 0 takes every core)
    std::filesystem::path blend;      ///< the scene
    std::filesystem::path driver;     ///< OutputLayout::blenderDriver
    std::filesystem::path chunkFile;  ///< OutputLayout::blenderChunk: the frames to render
    BlenderEngine engine = BlenderEngine::Workbench;
    int samples = 16;
    int width = 320;
    int height = 240;
};

/// The argument list after the program name, as `render` runs Blender and `emit`'s
/// render.sh writes it: `-b -t THREADS --factory-startup -Y SCENE.blend --python DRIVER --
/// CHUNK ENGINE SAMPLES W H` (`-Y`: Python embedded in the .blend does not run).
std::vector<std::string> blenderChunkArguments(const BlenderChunkCommand& command);

class BlenderBackend : public RenderBackend {
  public:
    /// Finds Blender (Error(ToolMissing), exit 4, with the install command) and hashes
    /// its identity (cached in `identityCache`, see blenderIdentity), the .blend and its
    /// files once for the run.
    BlenderBackend(std::filesystem::path blend, int width, int height, BlenderRenderOptions options,
                   const std::filesystem::path& identityCache);

    std::string name() const override { return "blender"; }
    const std::string& invariantHash() const override { return invariantHash_; }
    /// The engine, the size, the samples (not for Workbench), then a blurred frame's
    /// sub-frame clocks.
    void forEachImageOption(const FrameJob& job,
                            const std::function<void(std::string_view)>& add) const override;
    std::filesystem::path sceneFile(const OutputLayout& layout, int frame) const override {
        return layout.blenderPose(frame);
    }
    bool canExtendChunk(const std::vector<const FrameJob*>&, const FrameJob&) const override {
        return true;  // the driver renders any frames in any order
    }
    ChunkLaunch launch(const ChunkRequest& chunk) const override;
    FailureDiagnosis diagnose(const std::string& log,
                              const std::filesystem::path& outDir) const override;
    ProcessCosts processCosts() const override { return {1.0, 3.4}; }

  private:
    std::filesystem::path blend_;
    int width_, height_;
    BlenderRenderOptions options_;
    std::filesystem::path blender_;
    std::string invariantHash_;
    std::vector<std::string> sharedOptions_;  ///< what every frame's options begin with
};

/// What a failed Blender's log says: its first error lines (a Python traceback, a read
/// error; not the EGL noise of a headless run), and whether it could not read the .blend.
FailureDiagnosis diagnoseBlenderLog(const std::string& log);

/// The jobs of a Blender render: each frame's pose text (blenderFrameText, with the
/// path's shutter for a blurred frame) and sub-frame times, filtered by `options.frames`
/// as frameJobs does.
std::vector<FrameJob> blenderFrameJobs(const CameraPath& path, const std::vector<Pose>& poses,
                                       const RenderOptions& options);

/// blenderFrameJobs' job of one pose, as a FrameJobMaker (render/frame_jobs.h).
FrameJobMaker blenderJobMaker(const CameraPath& path);

}  // namespace flypath
