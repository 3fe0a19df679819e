#pragma once
/// A child process started with posix_spawn, owned by one object (RAII): a
/// child still running when its ChildProcess is destroyed is killed and
/// reaped, so no error path leaves povray processes behind.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace flypath {

/// How a child ended.
struct ExitStatus {
    bool signaled = false;  ///< ended by a signal (then `signal` is set)
    int code = 0;           ///< exit code when !signaled
    int signal = 0;
    double cpuSeconds = 0.0;  ///< user + system time of the child
    bool ok() const { return !signaled && code == 0; }
    /// "exit code 1", "killed by signal 9 (Killed)".
    std::string describe() const;
};

class ChildProcess {
  public:
    struct Spec {
        std::vector<std::string> argv;     ///< argv[0] is the program (path or PATH name)
        std::filesystem::path workingDir;  ///< empty: the parent's
        std::filesystem::path outputFile;  ///< stdout and stderr (truncated); empty: /dev/null
    };

    /// Starts the child in its own process group (so a terminal's Ctrl-C
    /// reaches only flypath, which stops the children itself) with stdin from
    /// /dev/null. Throws Error(IoError) when the working folder or the output
    /// file cannot be used, or the program cannot be run.
    explicit ChildProcess(const Spec& spec);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ChildProcess(ChildProcess&& other) noexcept;
    ChildProcess& operator=(ChildProcess&& other) noexcept;

    pid_t pid() const { return pid_; }
    /// A descriptor that poll() reports readable once the child has exited
    /// (a pidfd), or -1 when the kernel has none: then poll with a timeout.
    int exitFd() const { return pidfd_; }

    /// Reaps the child if it has exited; true once it has.
    bool tryWait();
    /// Blocks until the child exits.
    void wait();
    bool finished() const { return finished_; }
    /// Valid once finished().
    const ExitStatus& status() const { return status_; }

    /// Sends `signal` to the child's process group (no-op once finished).
    void signal(int signal);
    /// SIGTERM, up to `grace` to exit, then SIGKILL; reaps the child.
    void stop(std::chrono::milliseconds grace);

  private:
    void release();
    pid_t pid_ = -1;
    int pidfd_ = -1;
    bool finished_ = false;
    ExitStatus status_;
};

}  // namespace flypath
