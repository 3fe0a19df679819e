#pragma once
/// The one owner of an output folder's layout (OUTDIR):
///   pov/frame_NNNN.pov     the frame's scene (see pov/scene_writer.h)
///   frames/frame_NNNN.png  the finished frame
///   logs/frame_NNNN.log    povray's output for the frame; a failed first
///                          attempt's log is kept as frame_NNNN.attempt1.log
///   pov/chunk_FFFF-LLLL.pov  the driver scene of a chunk (frames FFFF to
///                          LLLL in one povray process, render/povray/povray_backend.h)
///   logs/chunk_FFFF-LLLL.log the chunk's log; each of its frames'
///                          logs/frame_NNNN.log is a hard link to it
///   manifest.json          per-frame content hashes and what the frames are
///                          of (render/manifest.h)
///   manifest.journal       entries committed since a large manifest.json was
///                          last written whole (render/manifest_journal_pvt.h)
///   manifest.d/            lock-free runs' fragments (render/manifest.h)
///   index.html, report/    the report page and its data (report/report_page.h)
///   .lock                  flock for manifest updates
///   animation.gif, animation.mp4, contact_sheet.png   `flypath assemble`'s outputs
/// NNNN is the frame's file number (FrameNaming: padded to the width of the
/// path's last one, at least 4 digits, optionally counted from
/// `--start-number`).
/// and the temporary names frames are written under before the rename that
/// puts them in place (core/atomic_file.h names them all).

#include <filesystem>
#include <string>
#include <vector>

namespace flypath {

/// How frame files are named: `frame_` and the file number, zero-padded to
/// `digits`. A path's frames all get the width of its last file number, so
/// that they sort by name in frame order (`frame_09999`, `frame_10000`).
struct FrameNaming {
    int digits = 4;       ///< at least this many digits (more when a number needs them)
    int startNumber = 0;  ///< the file number of frame 0 (`--start-number`)

    /// `frame_0007` for frame 7 (at startNumber 0).
    std::string stem(int frame) const;
    /// The frame a file number names (file number - startNumber).
    long long frameOf(long long fileNumber) const { return fileNumber - startNumber; }
    /// The naming for a path of `frameCount` frames: as many digits as its
    /// last file number (startNumber + frameCount - 1) has, at least 4.
    static FrameNaming forFrames(int frameCount, int startNumber = 0);
    bool operator==(const FrameNaming& o) const {
        return digits == o.digits && startNumber == o.startNumber;
    }
    bool operator!=(const FrameNaming& o) const { return !(*this == o); }
};

/// One frame image file of a folder (`frame_<digits>.png`).
struct FrameFile {
    int number = 0;              ///< the number in its name (0-based unless --start-number)
    std::filesystem::path file;  ///< e.g. OUTDIR/frames/frame_0007.png
};

/// A frame image file's number and name in its folder: what scanFrameNames lists
/// (a path for each of a million frames took 600 MB, issue 22). The name is kept as
/// the width of its digits: `frame_` + the number zero-padded to it + `.png`.
struct FrameName {
    int number = 0;
    int width = 4;  ///< digits in the name, leading zeros included
    /// e.g. frame_0007.png
    std::string name() const;
};

/// scanFrames without the paths: the names in `dir`, sorted and checked alike.
std::vector<FrameName> scanFrameNames(const std::filesystem::path& dir);

/// Every `frame_<digits>.png` in `dir`, sorted by number; the digits may have
/// any width (`frame_0000000007.png` is 7). Other files (temporaries, logs)
/// are ignored. Throws Error(BadInput) when `dir` is not a directory, when two
/// files name one number, and when a number is beyond 2147483647, naming the
/// file.
std::vector<FrameFile> scanFrames(const std::filesystem::path& dir);

class OutputLayout {
  public:
    /// The layout under `root`. An empty root names every file relative to
    /// OUTDIR, as povray sees them: it runs with OUTDIR as its working folder.
    explicit OutputLayout(std::filesystem::path root = {}, FrameNaming naming = {})
        : root_(std::move(root)), naming_(naming) {}

    /// The default names of assemble's outputs in OUTDIR.
    static constexpr const char* kGif = "animation.gif";
    static constexpr const char* kMp4 = "animation.mp4";
    static constexpr const char* kSheet = "contact_sheet.png";

    const std::filesystem::path& root() const { return root_; }
    const FrameNaming& naming() const { return naming_; }
    std::filesystem::path povDir() const { return root_ / "pov"; }
    std::filesystem::path framesDir() const { return root_ / "frames"; }
    std::filesystem::path logsDir() const { return root_ / "logs"; }

    /// pov/frame_NNNN.pov
    std::filesystem::path scene(int frame) const;
    /// frames/frame_NNNN.png
    std::filesystem::path image(int frame) const;
    /// frames/frame_NNNN.tmp-PID-MACHINE.png: where this process's povray writes the
    /// frame (the extension last, for povray's +O).
    std::filesystem::path imageTemporary(int frame) const;
    /// POV-Ray's render-state file for the image it writes to
    /// `imageTemporary` (it names it after +O): frames/frame_NNNN.tmp-PID.pov-state.
    /// A povray stopped by a signal leaves it behind (250 MB for two large frames).
    static std::filesystem::path renderState(const std::filesystem::path& imageTemporary);
    /// Removes a frame's temporaries: the image povray writes and its render state.
    static void removeFrameTemporaries(const std::filesystem::path& imageTemporary);
    /// logs/frame_NNNN.log
    std::filesystem::path log(int frame) const;
    /// logs/frame_NNNN.attempt1.log: a failed first attempt's log, kept when
    /// povray runs again.
    std::filesystem::path firstAttemptLog(int frame) const;
    /// pov/chunk_FFFF-LLLL.pov: the driver scene of a chunk of frames.
    std::filesystem::path chunkScene(int first, int last) const;
    /// logs/chunk_FFFF-LLLL.log
    std::filesystem::path chunkLog(int first, int last) const;
    /// frames/chunk_FFFF-LLLL.tmp-PID_.png: the name a chunk's povray is given
    /// (+O); it writes frame k of the chunk as `...tmp-PID_<k>.png`.
    std::filesystem::path chunkImageTemporary(int first, int last) const;
    std::filesystem::path manifest() const { return root_ / "manifest.json"; }
    /// Blender renders (render/blender/blender_backend.h): blender/frame_NNNN.py, each frame's
    /// pose; blender/chunk_FFFF-LLLL.txt, a run's frames; blender/render_frames.py, the
    /// driver script; blender/identity.txt, Blender's identity (blenderIdentity's cache).
    std::filesystem::path blenderDir() const { return root_ / "blender"; }
    std::filesystem::path blenderPose(int frame) const;
    std::filesystem::path blenderChunk(int first, int last) const;
    std::filesystem::path blenderDriver() const { return blenderDir() / "render_frames.py"; }
    std::filesystem::path blenderIdentityCache() const { return blenderDir() / "identity.txt"; }
    /// index.html: `flypath render`'s report page; its data is in reportDir().
    std::filesystem::path reportPage() const { return root_ / "index.html"; }
    std::filesystem::path reportDir() const { return root_ / "report"; }
    std::filesystem::path lock() const { return root_ / ".lock"; }

    /// Creates OUTDIR, pov/, frames/ and logs/, and checks that OUTDIR is
    /// writable. Throws Error(IoError) naming the folder.
    void create() const;
    /// Removes the temporaries in OUTDIR, pov/, frames/ and blender/ that runs which no
    /// longer exist left behind (killed with SIGKILL, or a crash), their
    /// povray's render-state files among them; a live run's temporaries are
    /// kept. In frames/ only names flypath gives (`frame_N.tmp-PID.png`,
    /// `frame_N.tmp-PID.pov-state`, `frame_N.png.tmp-PID`) are candidates.
    void removeStaleTemporaries() const;
    /// Removes this process's temporaries in frames/: whatever a renderer
    /// it started wrote there and did not finish.
    void removeOwnTemporaries() const;

    /// Removes frame `frame`'s image, scene and logs (all names of it).
    void removeFrame(int frame) const;

  private:
    std::filesystem::path root_;
    FrameNaming naming_;
};

}  // namespace flypath
