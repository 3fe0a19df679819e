#pragma once
/// POV-Ray 3.7 behind the render backend seam (render/render_backend.h).
///
/// A chunk of one frame runs as `flypath render` always ran it:
/// `povray -D +Ipov/frame_NNNN.pov +Oframes/<temporary>.png +FN +WW +HH
/// (antialiasing) +K<time> +L<scene folder> +WT<threads>`.
///
/// A chunk of several frames runs POV-Ray's own animation loop over a driver
/// scene, `pov/chunk_FFFF-LLLL.pov`, that includes each frame's own scene by
/// `frame_number` (`#switch`), with `+KFI0 +KFF<n-1>` and `+KI<first time>
/// +KF<last time>`, so that POV-Ray's `clock` is each frame's time (POV-Ray
/// computes it as KI + frame_number (KF - KI) / (n - 1) and keeps it in single
/// precision, as it keeps `+K<time>`). Hence a chunk must be frames whose
/// times form an arithmetic progression (canExtendChunk). The per-frame scene
/// files are unchanged: they are what a user inspects and what is hashed, and
/// a frame's hash does not depend on the chunk it rendered in. POV-Ray writes
/// the n images as `frames/chunk_FFFF-LLLL.tmp-PID_<k>.png`, k = 0 .. n-1
/// zero-padded to the digits of n-1, and closes each before it parses the
/// next frame.
///
/// Measured costs (processCosts): one povray start and shut-down about
/// 0.065 CPU-s (25 one-frame processes took 3.2 CPU-s where one process
/// rendering the 25 frames took 1.5), and about 0.3 s of wall time shutting
/// down after the last image.

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "render/povray/povray.h"
#include "render/render_backend.h"
#include "render/render_options.h"

namespace flypath {

class PovrayBackend : public RenderBackend {
  public:
    /// Finds povray (Error(ToolMissing) with the install command), starts
    /// `povray --version` for its identity, and finds the scene's files
    /// (pov/scene_dependencies.h; Error(IoError) when one cannot be read).
    PovrayBackend(RenderSetup setup, RenderOptions options);

    std::string name() const override { return "povray"; }
    /// Worked out once, on first use: povray's identity (waiting for its
    /// `--version`, which runs meanwhile: 0.2 s of wall time a first render
    /// spends starting frames instead) and the scene's files by content.
    const std::string& invariantHash() const override;
    /// povrayImageOptions, then a blurred frame's sub-frame clocks.
    void forEachImageOption(const FrameJob& job,
                            const std::function<void(std::string_view)>& add) const override;
    bool canExtendChunk(const std::vector<const FrameJob*>& run,
                        const FrameJob& next) const override;
    /// The INI file (and link) through which povray finds the scene's folder
    /// (render/povray/povray_library.h).
    std::unique_ptr<BackendRun> beginRun(const OutputLayout& layout) const override;
    ChunkLaunch launch(const ChunkRequest& chunk) const override;
    FailureDiagnosis diagnose(const std::string& log,
                              const std::filesystem::path& outDir) const override;
    ProcessCosts processCosts() const override { return {0.065, 0.3}; }

  private:
    struct Dependency {
        std::filesystem::path file;
        std::string portableName;  ///< what the hash names it by
    };
    RenderSetup setup_;
    RenderOptions options_;
    std::filesystem::path executable_;
    PovrayIdentity identity_;
    std::vector<Dependency> dependencies_;
    std::vector<std::string> pictureOptions_;  ///< povrayPictureOptions: every frame's
    mutable std::once_flag invariantOnce_;
    mutable std::string invariantHash_;
};

/// The driver scene of a chunk: `#switch (frame_number)` over the frames'
/// scene files (relative to OUTDIR), one `#include` each.
std::string chunkDriverText(const ChunkRequest& chunk);

}  // namespace flypath
