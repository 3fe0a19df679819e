#pragma once
/// `flypath status OUTDIR [--json]`: which frames of an OUTDIR's selection are
/// done, missing or stale, and, for an OUTDIR `flypath farm` made, which
/// chunks are incomplete. What resubmit.sh and progress checks use.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "commands/render_command.h"
#include "render/blender/blender_backend.h"

namespace flypath {

struct StatusCommandOptions {
    std::filesystem::path outDir;
    /// The path file. An OUTDIR `flypath farm` made is checked against its own
    /// settings (farm/render.yaml), which win; one `flypath render` made,
    /// against the manifest's record (path, orientation, size, quality,
    /// selection, naming), its path file replaced by this one when given. An
    /// OUTDIR with neither (lock-free runs only, an older flypath's) needs it:
    /// the whole path at its own size, preview quality.
    std::filesystem::path pathFile;
    /// The programs (their identity is in every hash): always these, never ones
    /// a file in OUTDIR names (farm/render.yaml's record only draws a warning
    /// when it differs). For an OUTDIR `flypath farm` did not make, also the
    /// renderer and Blender's engine and samples, which no record holds.
    std::string povray = "povray";
    std::optional<Renderer> renderer;
    BlenderRenderOptions blender;
    bool json = false;
    /// Print only the incomplete chunks' indices, comma-separated (for
    /// `sbatch --array`), an empty line when none.
    bool incompleteChunks = false;
    /// `--full`: decode every frame (render's frame check), trusting no stamp the
    /// manifest recorded (render/frame_verifier.h: a frame whose file has the size,
    /// mtime and inode it had when it was checked is otherwise taken as whole).
    bool full = false;
    bool quiet = false;    ///< `--quiet`: no warnings or notes, only the status
    bool verbose = false;  ///< `--verbose`: say on `err` what is checked against what
};

/// The state of one OUTDIR against what its path would render now.
struct OutputStatus {
    std::vector<int> selection;  ///< the frames the OUTDIR is to hold
    std::vector<int> done;       ///< the image reads back and its hash is today's
    std::vector<int> missing;    ///< no image, or one that does not read back (when decoded)
    std::vector<int> stale;      ///< an image whose manifest hash differs from today's
    int chunkSize = 0;           ///< 0: not made by `flypath farm`
    std::vector<int> incompleteChunks;
    bool complete() const { return missing.empty() && stale.empty(); }
};

/// Computes the status. Throws Error: BadInput when OUTDIR has neither farm
/// settings nor a record and no path file is given, or the path is invalid;
/// ToolMissing without the renderer (its identity is part of every hash).
OutputStatus outputStatus(const StatusCommandOptions& options, std::ostream& err);

/// Prints the status (text, JSON or the chunk list); returns 0 when every
/// selected frame is done, 1 when not.
int runStatus(const StatusCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
