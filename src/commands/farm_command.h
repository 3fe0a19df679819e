#pragma once
/// `flypath farm slurm PATH.yaml -o OUTDIR --chunk-size N ...`: the files that
/// render a path on a Slurm cluster as a job array, one task per chunk of N
/// frames, then assemble it (OUTDIR/farm/, docs/farms.md).

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "render/farm_settings.h"

namespace flypath {

struct FarmCommandOptions {
    FarmSettings settings;         ///< path, selection, options that change pixels, chunk size
    std::filesystem::path outDir;  ///< empty: out/<path file's stem>
    int threadsPerProcess = 1;     ///< `--threads`, passed on to every task
    double frameTimeoutSeconds = 600.0;
    std::optional<int> maxRunning;   ///< `--max-running M`: the array's `%M`
    std::string partition;           ///< `--partition`; empty: the cluster's default
    std::string time;                ///< `--time`; empty: the partition's limit
    std::optional<int> cpusPerTask;  ///< `--cpus-per-task`; unset: Slurm's default (1)
    bool lockFreeManifest = false;   ///< tasks render with --lock-free-manifest
    bool submit = false;             ///< run submit.sh and print the job ids
    bool quiet = false;              ///< `--quiet`: print only the job ids (and errors)
    bool verbose = false;            ///< `--verbose`: say on `err` what each file written does
    std::filesystem::path flypath;   ///< the flypath the jobs run (this one, absolute)
};

/// Writes OUTDIR/farm/ (render.yaml, render.sbatch, assemble.sbatch,
/// submit.sh, resubmit.sh, logs/) and, with `submit`, runs submit.sh. Returns
/// 0, or submit.sh's failure as IoError (5); throws Error for bad input (2).
int runFarmSlurm(const FarmCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flypath
