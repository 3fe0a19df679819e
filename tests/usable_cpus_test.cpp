// usableCpus: the affinity mask, cgroup CPU quotas and SLURM_CPUS_PER_TASK
// (core/usable_cpus.h).

#include <catch2/catch.hpp>

#include <sched.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "core/usable_cpus.h"

using namespace flypath;
using namespace flypath::cpu_limits;
namespace fs = std::filesystem;

namespace {

/// An empty fake file-system root under the build tree's test output.
fs::path fakeRoot(const std::string& name) {
    const fs::path dir = fs::path(FLYPATH_TEST_OUTPUT_DIR) / "usable_cpus_test" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void writeFile(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

// Debian 12 in a container with cgroup v2 only, and a hybrid v1 machine (this one).
const std::string kMountinfoV2 =
    "24 1 0:22 / /sys/fs/cgroup rw,nosuid,nodev,noexec,relatime shared:9 - cgroup2 cgroup2 "
    "rw,nsdelegate,memory_recursiveprot\n";
const std::string kMountinfoV1 =
    "30 25 0:26 / /sys/fs/cgroup/cpu,cpuacct rw,nosuid,nodev,noexec,relatime shared:12 - cgroup "
    "cgroup rw,cpu,cpuacct\n"
    "31 25 0:27 / /sys/fs/cgroup/cpuset rw,nosuid,nodev,noexec,relatime shared:13 - cgroup "
    "cgroup rw,cpuset\n";

/// Restores the test process's affinity mask on every path.
struct AffinityGuard {
    cpu_set_t saved;
    AffinityGuard() { REQUIRE(::sched_getaffinity(0, sizeof saved, &saved) == 0); }
    ~AffinityGuard() { ::sched_setaffinity(0, sizeof saved, &saved); }
};

}  // namespace

TEST_CASE("cgroup v2: the smallest cpu.max of the cgroup and its ancestors", "[core]") {
    const fs::path root = fakeRoot("v2");
    writeFile(root / "sys/fs/cgroup/cpu.max", "max 100000\n");
    writeFile(root / "sys/fs/cgroup/job/cpu.max", "150000 100000\n");
    writeFile(root / "sys/fs/cgroup/job/step/cpu.max", "max 100000\n");
    const auto quota = cgroupCpuQuota("0::/job/step\n", kMountinfoV2, root);
    REQUIRE(quota);
    CHECK(*quota == Approx(1.5));
    CHECK(combine(8, quota, std::nullopt, 8).count == 2);  // rounded up
    CHECK(combine(8, quota, std::nullopt, 8).limitedBy == "the cgroup CPU quota");

    writeFile(root / "sys/fs/cgroup/job/cpu.max", "max 100000\n");
    CHECK_FALSE(cgroupCpuQuota("0::/job/step\n", kMountinfoV2, root));
}

TEST_CASE("cgroup v1: cfs_quota_us over cfs_period_us of the cpu controller", "[core]") {
    const fs::path root = fakeRoot("v1");
    const fs::path dir = root / "sys/fs/cgroup/cpu,cpuacct/slurm/job7";
    writeFile(dir / "cpu.cfs_quota_us", "50000\n");
    writeFile(dir / "cpu.cfs_period_us", "100000\n");
    const std::string cgroup = "5:cpuset:/\n4:cpu,cpuacct:/slurm/job7\n1:name=systemd:/\n";
    const auto quota = cgroupCpuQuota(cgroup, kMountinfoV1, root);
    REQUIRE(quota);
    CHECK(*quota == Approx(0.5));
    CHECK(combine(2, quota, std::nullopt, 2).count == 1);

    writeFile(dir / "cpu.cfs_quota_us", "-1\n");  // no limit
    CHECK_FALSE(cgroupCpuQuota(cgroup, kMountinfoV1, root));
    CHECK_FALSE(cgroupCpuQuota("", "", root));  // nothing mounted: no quota, no error
}

TEST_CASE("SLURM_CPUS_PER_TASK counts only as a positive whole number", "[core]") {
    CHECK(slurmCpusPerTask("3") == 3);
    CHECK_FALSE(slurmCpusPerTask(nullptr));
    CHECK_FALSE(slurmCpusPerTask(""));
    CHECK_FALSE(slurmCpusPerTask("0"));
    CHECK_FALSE(slurmCpusPerTask("2x"));
    CHECK_FALSE(slurmCpusPerTask("-4"));
    const UsableCpus cpus = combine(16, std::nullopt, 3, 16);
    CHECK(cpus.count == 3);
    CHECK(cpus.limitedBy == "SLURM_CPUS_PER_TASK");
    CHECK(combine(std::nullopt, std::nullopt, std::nullopt, 0).count == 1);
}

TEST_CASE("usableCpuCount follows this process's affinity mask (taskset -c 0)", "[core]") {
    AffinityGuard guard;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu() >= 0 ? sched_getcpu() : 0, &one);
    REQUIRE(::sched_setaffinity(0, sizeof one, &one) == 0);
    CHECK(affinityCount() == 1);
    CHECK(usableCpuCount() == 1);
    if (std::thread::hardware_concurrency() > 1)
        CHECK(usableCpus().limitedBy == "the CPU affinity mask");
}
