#include "core/usable_cpus.h"

#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/messages.h"

namespace flypath {

namespace fs = std::filesystem;

namespace cpu_limits {

std::optional<int> affinityCount() {
    // A set as large as the kernel's mask: glibc's fixed cpu_set_t holds 1024
    // CPUs, and sched_getaffinity fails (EINVAL) on a machine with more.
    for (int cpus = 1024; cpus <= (1 << 20); cpus *= 2) {
        cpu_set_t* set = CPU_ALLOC(static_cast<size_t>(cpus));
        if (!set)
            return std::nullopt;
        const size_t size = CPU_ALLOC_SIZE(static_cast<size_t>(cpus));
        CPU_ZERO_S(size, set);
        const bool ok = ::sched_getaffinity(0, size, set) == 0;
        const int count = ok ? CPU_COUNT_S(size, set) : 0;
        CPU_FREE(set);
        if (ok)
            return count > 0 ? std::optional<int>(count) : std::nullopt;
        if (errno != EINVAL)
            return std::nullopt;
    }
    return std::nullopt;
}

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, separator))
        parts.push_back(part);
    return parts;
}

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> result;
    std::istringstream in(line);
    std::string word;
    while (in >> word)
        result.push_back(word);
    return result;
}

bool contains(const std::vector<std::string>& items, const std::string& item) {
    return std::find(items.begin(), items.end(), item) != items.end();
}

/// mountinfo writes a space in a path as \040 (and \011, \012, \134 alike).
std::string unescapeMountPath(const std::string& text) {
    std::string path;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 3 < text.size()) {
            const std::string octal = text.substr(i + 1, 3);
            if (octal.size() == 3 && octal.find_first_not_of("01234567") == std::string::npos) {
                path += static_cast<char>(std::stoi(octal, nullptr, 8));
                i += 3;
                continue;
            }
        }
        path += text[i];
    }
    return path;
}

/// A cgroup file system mounted: where, and which part of the hierarchy.
struct CgroupMount {
    fs::path mountPoint;
    std::string root;  ///< the hierarchy's path mounted there ("/" usually)
};

/// The cgroup2 mount (`v2`), or the cgroup v1 mount holding the cpu controller.
std::optional<CgroupMount> findMount(const std::string& mountinfo, bool v2) {
    for (const std::string& line : split(mountinfo, '\n')) {
        const std::vector<std::string> f = words(line);
        const auto dash = std::find(f.begin(), f.end(), "-");
        if (f.size() < 5 || dash == f.end() || f.end() - dash < 4)
            continue;
        const std::string& type = *(dash + 1);
        const bool match =
            v2 ? type == "cgroup2" : type == "cgroup" && contains(split(*(dash + 3), ','), "cpu");
        if (match)
            return CgroupMount{unescapeMountPath(f[4]), unescapeMountPath(f[3])};
    }
    return std::nullopt;
}

/// The cgroup's path in the v2 hierarchy ("0::/path") or the v1 cpu one
/// ("4:cpu,cpuacct:/path").
std::optional<std::string> cgroupPath(const std::string& procSelfCgroup, bool v2) {
    for (const std::string& line : split(procSelfCgroup, '\n')) {
        const size_t first = line.find(':');
        const size_t second = first == std::string::npos ? first : line.find(':', first + 1);
        if (second == std::string::npos)
            continue;
        const std::string controllers = line.substr(first + 1, second - first - 1);
        if (v2 ? (line.substr(0, first) == "0" && controllers.empty())
               : contains(split(controllers, ','), "cpu"))
            return line.substr(second + 1);
    }
    return std::nullopt;
}

std::optional<std::string> readTrimmed(const fs::path& file) {
    std::optional<std::string> text = tryReadWholeFile(file);
    if (!text)
        return std::nullopt;
    const std::vector<std::string> w = words(*text);
    if (w.empty())
        return std::nullopt;
    std::string joined = w[0];
    for (size_t i = 1; i < w.size(); ++i)
        joined += " " + w[i];
    return joined;
}

std::optional<double> positiveNumber(const std::string& text) {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(value > 0.0) || !std::isfinite(value))
        return std::nullopt;
    return value;
}

/// `cpu.max`: "QUOTA PERIOD" or "max PERIOD".
std::optional<double> quotaV2(const fs::path& dir) {
    const std::optional<std::string> text = readTrimmed(dir / "cpu.max");
    if (!text)
        return std::nullopt;
    const std::vector<std::string> w = words(*text);
    if (w.size() != 2 || w[0] == "max")
        return std::nullopt;
    const auto quota = positiveNumber(w[0]);
    const auto period = positiveNumber(w[1]);
    if (!quota || !period)
        return std::nullopt;
    return *quota / *period;
}

/// cpu.cfs_quota_us (-1: none) over cpu.cfs_period_us.
std::optional<double> quotaV1(const fs::path& dir) {
    const std::optional<std::string> quotaText = readTrimmed(dir / "cpu.cfs_quota_us");
    const std::optional<std::string> periodText = readTrimmed(dir / "cpu.cfs_period_us");
    if (!quotaText || !periodText)
        return std::nullopt;
    const auto quota = positiveNumber(*quotaText);
    const auto period = positiveNumber(*periodText);
    if (!quota || !period)
        return std::nullopt;
    return *quota / *period;
}

std::optional<double> smaller(std::optional<double> a, std::optional<double> b) {
    if (!a)
        return b;
    if (!b)
        return a;
    return std::min(*a, *b);
}

}  // namespace

std::optional<double> cgroupCpuQuota(const std::string& procSelfCgroup,
                                     const std::string& mountinfo, const fs::path& fsRoot) {
    std::optional<double> quota;
    for (const bool v2 : {true, false}) {
        const std::optional<CgroupMount> mount = findMount(mountinfo, v2);
        const std::optional<std::string> path = cgroupPath(procSelfCgroup, v2);
        if (!mount || !path)
            continue;
        // The part of the cgroup's path below the mounted root (a container
        // sees its own cgroup as the mount's root).
        std::string below = *path;
        if (mount->root != "/" && below.compare(0, mount->root.size(), mount->root) == 0)
            below = below.substr(mount->root.size());
        const fs::path top = fsRoot / mount->mountPoint.relative_path();
        fs::path dir = (top / fs::path(below).relative_path()).lexically_normal();
        // Limits of every ancestor apply too: walk up to the mount point.
        for (;;) {
            quota = smaller(quota, v2 ? quotaV2(dir) : quotaV1(dir));
            if (dir == top.lexically_normal() || !dir.has_relative_path() ||
                dir.parent_path() == dir)
                break;
            dir = dir.parent_path();
        }
    }
    return quota;
}

std::optional<int> slurmCpusPerTask(const char* value) {
    if (!value || !*value)
        return std::nullopt;
    char* end = nullptr;
    const long count = std::strtol(value, &end, 10);
    if (*end != '\0' || count <= 0 || count > (1 << 20))
        return std::nullopt;
    return static_cast<int>(count);
}

UsableCpus combine(std::optional<int> affinity, std::optional<double> quota,
                   std::optional<int> slurm, int machineCpus) {
    UsableCpus cpus{std::max(1, machineCpus), "the machine's CPU count"};
    const auto limit = [&cpus](int count, const char* source) {
        count = std::max(1, count);
        if (count < cpus.count)
            cpus = {count, source};
    };
    if (affinity)
        limit(*affinity, "the CPU affinity mask");
    if (quota)
        limit(static_cast<int>(std::min(std::ceil(*quota), 1048576.0)), "the cgroup CPU quota");
    if (slurm)
        limit(*slurm, "SLURM_CPUS_PER_TASK");
    return cpus;
}

}  // namespace cpu_limits

UsableCpus usableCpus() {
    const std::optional<int> affinity = cpu_limits::affinityCount();
    const std::optional<double> quota =
        cpu_limits::cgroupCpuQuota(tryReadWholeFile("/proc/self/cgroup").value_or(""),
                                   tryReadWholeFile("/proc/self/mountinfo").value_or(""), "/");
    const std::optional<int> slurm =
        cpu_limits::slurmCpusPerTask(std::getenv("SLURM_CPUS_PER_TASK"));
    const int machine = static_cast<int>(std::thread::hardware_concurrency());
    return cpu_limits::combine(affinity, quota, slurm,
                               machine > 0 ? machine : affinity.value_or(1));
}

int usableCpuCount() {
    return usableCpus().count;
}

std::string capNote(const std::string& option, int requested, const UsableCpus& cpus) {
    if (requested <= cpus.count)
        return {};
    return messageLine(MessageKind::Note, option + " " + std::to_string(requested) +
                                              " is more than the " + std::to_string(cpus.count) +
                                              (cpus.count == 1 ? " CPU" : " CPUs") +
                                              " flypath may use (limited by " + cpus.limitedBy +
                                              "); using " + std::to_string(cpus.count)) +
           "\n";
}

}  // namespace flypath
