#pragma once
/// How many CPUs flypath may use: the one answer for its default process and
/// thread counts (`render`, povray's +WT) and for anything that sizes work to
/// the machine (Slurm tasks). std::thread::hardware_concurrency() counts the
/// machine's CPUs, not the ones a job was given: under `taskset -c 0` it said
/// 2 here, and up to 21 povray processes ran with +WT2 on one CPU.

#include <filesystem>
#include <optional>
#include <string>

namespace flypath {

/// The count and what set it.
struct UsableCpus {
    int count = 1;  ///< at least 1
    /// What limits the count, for messages: "the CPU affinity mask",
    /// "the cgroup CPU quota (cpu.max)", "SLURM_CPUS_PER_TASK".
    std::string limitedBy;
};

/// The smallest of: the CPUs in this process's affinity mask
/// (sched_getaffinity), its cgroup's CPU quota rounded up (cgroup v2
/// `cpu.max` of its cgroup and every ancestor; cgroup v1 `cpu.cfs_quota_us` /
/// `cpu.cfs_period_us`), and SLURM_CPUS_PER_TASK when it is set to a positive
/// whole number. At least 1. Reads a few files in /proc and /sys each call.
UsableCpus usableCpus();

/// usableCpus().count.
int usableCpuCount();

/// When `requested` is more than `cpus`, the note a command prints before
/// using cpus.count instead: "flypath: note: --threads 64 is more than the 2
/// CPUs flypath may use (limited by the CPU affinity mask); using 2\n".
/// Otherwise empty.
std::string capNote(const std::string& option, int requested, const UsableCpus& cpus);

/// The pieces, separately testable.
namespace cpu_limits {

/// CPUs in this process's affinity mask; nullopt when the kernel will not say.
std::optional<int> affinityCount();

/// The CPU quota in CPUs (quota / period) of the cgroup that `procSelfCgroup`
/// (the text of /proc/self/cgroup) names, found through the mounts in
/// `mountinfo` (the text of /proc/self/mountinfo) with every file read under
/// `fsRoot` ("/" normally; a test's fake tree otherwise). cgroup v2: the
/// smallest `cpu.max` of the cgroup and its ancestors; v1: the cpu
/// controller's cfs quota. nullopt when there is no limit or nothing can be read.
std::optional<double> cgroupCpuQuota(const std::string& procSelfCgroup,
                                     const std::string& mountinfo,
                                     const std::filesystem::path& fsRoot);

/// A positive whole number, as SLURM_CPUS_PER_TASK must be; nullopt otherwise
/// (unset, empty, "0", "2x").
std::optional<int> slurmCpusPerTask(const char* value);

/// Combines the limits: the smallest, rounding a quota up, at least 1.
UsableCpus combine(std::optional<int> affinity, std::optional<double> quota,
                   std::optional<int> slurm, int machineCpus);

}  // namespace cpu_limits

}  // namespace flypath
