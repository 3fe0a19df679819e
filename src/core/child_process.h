#pragma once
/// Child processes: the one way flypath starts a program (povray, ffmpeg) and
/// the one PATH search.
///
/// A child is owned by one object (RAII): a child still running when its
/// ChildProcess is destroyed is killed and reaped, so no error path leaves
/// processes behind, and every child gets SIGKILL when flypath dies, even by
/// SIGKILL (PR_SET_PDEATHSIG), so no povray outlives it as an orphan. The
/// kernel sends that signal when the *thread* that started the child ends:
/// start children from a thread that lives as long as they should (flypath
/// starts them all from its main thread).

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/unique_fd.h"

namespace flypath {

/// The first executable file `name` in the colon-separated `searchPath`
/// (PATH's syntax; an empty entry means the current directory).
std::optional<std::filesystem::path> findExecutable(const std::string& name,
                                                    const std::string& searchPath);

/// Where `program` is: a name containing '/' is taken as a path (when it is an
/// executable file); any other name is looked up on $PATH (unset:
/// /usr/local/bin:/usr/bin:/bin).
std::optional<std::filesystem::path> findOnPath(const std::string& program);
/// findOnPath, or Error(ExitCode::ToolMissing): "'PROGRAM' (WHAT) is not installed or
/// not on PATH; install it with: INSTALL_HINT".
std::filesystem::path requireOnPath(const std::string& program, const std::string& what,
                                    const std::string& installHint);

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
        /// stdout, and stderr unless captureStderr, written anew as a regular file
        /// (a FIFO, device or symbolic link of that name, which a shared OUTDIR may
        /// hold, is replaced, never written through or waited on); empty: /dev/null
        std::filesystem::path outputFile;
        /// stdin is a stream the parent writes with writeInput() and ends with
        /// closeInput(); otherwise /dev/null.
        bool pipeInput = false;
        /// stderr goes to an anonymous temporary file, read with capturedStderr().
        bool captureStderr = false;
        /// The child leads its own process group, so that a terminal's Ctrl-C
        /// reaches only flypath, which stops its children itself (povray). Off:
        /// the child shares flypath's group and gets the terminal's signals
        /// with it (ffmpeg, which flypath does not stop on Ctrl-C).
        bool ownProcessGroup = true;
    };

    /// Starts the child with default dispositions and an empty signal mask,
    /// whatever flypath inherited or installed, and a parent-death signal
    /// (SIGKILL). Throws Error(IoError) when the working folder or the output
    /// file cannot be used, or the program cannot be found or run.
    explicit ChildProcess(const Spec& spec);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ChildProcess(ChildProcess&& other) noexcept;
    ChildProcess& operator=(ChildProcess&& other) noexcept;

    pid_t pid() const { return pid_; }
    /// A descriptor that poll() reports readable once the child has exited
    /// (a pidfd), or -1 when the kernel has none: then poll with a timeout.
    int exitFd() const { return pidfd_.get(); }

    /// Writes to the child's stdin (Spec::pipeInput). The stream is a socket
    /// written with MSG_NOSIGNAL: a child that has closed its input makes this
    /// return false, never raises SIGPIPE.
    bool writeInput(const void* data, std::size_t size);
    /// Ends the child's input (end of file on its stdin).
    void closeInput();
    /// What the child wrote to stderr so far (Spec::captureStderr).
    std::string capturedStderr() const;

    /// Reaps the child if it has exited; true once it has.
    bool tryWait();
    /// Blocks until the child exits.
    void wait();
    bool finished() const { return finished_; }
    /// Valid once finished().
    const ExitStatus& status() const { return status_; }

    /// The child's own user + system CPU time so far (its threads, not its
    /// children), read from /proc; 0 when it cannot be read. Once finished(),
    /// status().cpuSeconds.
    double cpuSecondsSoFar() const;

    /// Sends `signal` to the child (to its process group when it leads one);
    /// a no-op once finished.
    void signal(int signal);
    /// SIGTERM, up to `grace` to exit, then SIGKILL; reaps the child.
    void stop(std::chrono::milliseconds grace);

  private:
    pid_t pid_ = -1;
    UniqueFd pidfd_;
    UniqueFd inputFd_;   ///< our end of the child's stdin (pipeInput)
    UniqueFd stderrFd_;  ///< the file holding the child's stderr (captureStderr)
    bool ownGroup_ = true;
    bool finished_ = false;
    ExitStatus status_;
};

/// Waits until every child has exited or `deadline` has passed, sleeping in
/// poll() on their exit descriptors; exited children are reaped. True when
/// all have exited.
bool waitForChildren(const std::vector<ChildProcess*>& children,
                     std::chrono::steady_clock::time_point deadline);

/// Stops every child under one deadline: SIGTERM to all at once, up to
/// `grace` for all of them to exit, then SIGKILL to the rest; reaps them all.
/// Stopping 16 children takes at most `grace` plus the kills, not 16 times it.
void stopChildren(const std::vector<ChildProcess*>& children, std::chrono::milliseconds grace);

/// Waits until every child has exited, asking `interrupted` (when given) every 100 ms;
/// once it says yes, stops them all (stopChildren with `grace`) and returns false. True
/// when all exited on their own.
bool waitOrStopChildren(const std::vector<ChildProcess*>& children,
                        const std::function<bool()>& interrupted,
                        std::chrono::milliseconds grace = std::chrono::seconds(2));

}  // namespace flypath
