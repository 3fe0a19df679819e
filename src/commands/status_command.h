#pragma once
/// `flypath status OUTDIR [--json]`: which frames of an OUTDIR's selection are
/// done, missing or stale, and, for an OUTDIR `flypath farm` made, which
/// chunks are incomplete. What resubmit.sh and progress checks use.

#include <filesystem>
#include <iosfwd>
#include <vector>

namespace flypath {

struct StatusCommandOptions {
    std::filesystem::path outDir;
    /// The path file, for an OUTDIR `flypath farm` did not make (whole path,
    /// the path's size, preview quality); a farm OUTDIR's own settings win.
    std::filesystem::path pathFile;
    bool json = false;
    /// Print only the incomplete chunks' indices, comma-separated (for
    /// `sbatch --array`), an empty line when none.
    bool incompleteChunks = false;
};

/// The state of one OUTDIR against what its path would render now.
struct OutputStatus {
    std::vector<int> selection;  ///< the frames the OUTDIR is to hold
    std::vector<int> done;       ///< the image reads back and its hash is today's
    std::vector<int> missing;    ///< no image, or one that does not read back
    std::vector<int> stale;      ///< an image whose manifest hash differs from today's
    int chunkSize = 0;           ///< 0: not made by `flypath farm`
    std::vector<int> incompleteChunks;
    bool complete() const { return missing.empty() && stale.empty(); }
};

/// Computes the status. Throws Error: BadInput when OUTDIR was not made by
/// `flypath farm` and no path file is given, or the path is invalid;
/// ToolMissing without povray (its identity is part of every hash).
OutputStatus outputStatus(const StatusCommandOptions& options, std::ostream& err);

/// Prints the status (text, JSON or the chunk list); returns 0 when every
/// selected frame is done, 1 when not.
int runStatus(const StatusCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
