#pragma once
/// The one owner of an output folder's layout (OUTDIR):
///   pov/frame_NNNN.pov     the frame's scene (see pov/scene_writer.h)
///   frames/frame_NNNN.png  the finished frame
///   logs/frame_NNNN.log    povray's output for the frame; a failed first
///                          attempt's log is kept as frame_NNNN.attempt1.log
///   manifest.json          per-frame content hashes (render/manifest.h)
///   index.html, report/    the report page and its data (report/report_page.h)
///   .lock                  flock for manifest updates
/// and the temporary names frames are written under before the rename that
/// puts them in place (core/atomic_file.h names them all).

#include <filesystem>

namespace flypath {

class OutputLayout {
  public:
    /// The layout under `root`. An empty root names every file relative to
    /// OUTDIR, as povray sees them: it runs with OUTDIR as its working folder.
    explicit OutputLayout(std::filesystem::path root = {}) : root_(std::move(root)) {}

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path povDir() const { return root_ / "pov"; }
    std::filesystem::path framesDir() const { return root_ / "frames"; }
    std::filesystem::path logsDir() const { return root_ / "logs"; }

    /// pov/frame_NNNN.pov
    std::filesystem::path scene(int frame) const;
    /// frames/frame_NNNN.png
    std::filesystem::path image(int frame) const;
    /// frames/frame_NNNN.tmp-PID.png: where this process's povray writes the
    /// frame (the extension last, for povray's +O).
    std::filesystem::path imageTemporary(int frame) const;
    /// logs/frame_NNNN.log
    std::filesystem::path log(int frame) const;
    /// logs/frame_NNNN.attempt1.log: a failed first attempt's log, kept when
    /// povray runs again.
    std::filesystem::path firstAttemptLog(int frame) const;
    std::filesystem::path manifest() const { return root_ / "manifest.json"; }
    /// index.html: `flypath render`'s report page; its data is in reportDir().
    std::filesystem::path reportPage() const { return root_ / "index.html"; }
    std::filesystem::path reportDir() const { return root_ / "report"; }
    std::filesystem::path lock() const { return root_ / ".lock"; }

    /// Creates OUTDIR, pov/, frames/ and logs/, and checks that OUTDIR is
    /// writable. Throws Error(IoError) naming the folder.
    void create() const;
    /// Removes the temporaries in OUTDIR, pov/ and frames/ that runs which no
    /// longer exist left behind (killed with SIGKILL, or a crash); a live run's
    /// temporaries are kept.
    void removeStaleTemporaries() const;

  private:
    std::filesystem::path root_;
};

}  // namespace flypath
