#include "core/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "core/interrupt_cleanup.h"
#include "core/unique_fd.h"

namespace flypath {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// `file` opened for writing from its start as a regular file: without following a
/// symbolic link or waiting for a FIFO's reader (O_NOFOLLOW, O_NONBLOCK), and with
/// whatever else holds the name (a FIFO, a device, a link) removed and replaced.
/// Invalid, with errno set, when that fails.
UniqueFd openOutputFile(const std::string& file) {
    constexpr int kFlags = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK;
    UniqueFd fd(::open(file.c_str(), kFlags | O_TRUNC, 0644));
    struct stat st {};
    if (!fd.valid() || ::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) {
        fd.reset();
        if (::unlink(file.c_str()) != 0 && errno != ENOENT)
            return UniqueFd();
        fd.reset(::open(file.c_str(), kFlags | O_EXCL, 0644));  // a new regular file
    }
    if (fd.valid())
        ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
    return fd;
}

bool isExecutableFile(const fs::path& file) {
    struct stat info {};
    return ::stat(file.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
           ::access(file.c_str(), X_OK) == 0;
}

}  // namespace

std::optional<fs::path> findExecutable(const std::string& name, const std::string& searchPath) {
    std::size_t begin = 0;
    while (begin <= searchPath.size()) {
        std::size_t end = searchPath.find(':', begin);
        if (end == std::string::npos)
            end = searchPath.size();
        const std::string dir = searchPath.substr(begin, end - begin);
        const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / name;
        if (isExecutableFile(candidate))
            return candidate;
        begin = end + 1;
    }
    return std::nullopt;
}

std::optional<fs::path> findOnPath(const std::string& program) {
    if (program.find('/') != std::string::npos) {
        if (isExecutableFile(program))
            return fs::path(program);
        return std::nullopt;
    }
    const char* path = std::getenv("PATH");
    return findExecutable(program, path ? path : "/usr/local/bin:/usr/bin:/bin");
}

fs::path requireOnPath(const std::string& program, const std::string& what,
                       const std::string& installHint) {
    const std::optional<fs::path> found = findOnPath(program);
    if (!found) {
        throw Error(ExitCode::ToolMissing, "'" + program + "' (" + what +
                                               ") is not installed or not on PATH; install it "
                                               "with: " +
                                               installHint);
    }
    return *found;
}

double ChildProcess::cpuSecondsSoFar() const {
    if (finished_)
        return status_.cpuSeconds;
    if (pid_ <= 0)
        return 0.0;
    char file[64];
    std::snprintf(file, sizeof file, "/proc/%d/stat", static_cast<int>(pid_));
    const UniqueFd fd(::open(file, O_RDONLY | O_CLOEXEC));
    if (!fd.valid())
        return 0.0;
    char text[1024];
    const ssize_t got = ::read(fd.get(), text, sizeof text - 1);
    if (got <= 0)
        return 0.0;
    text[got] = '\0';
    // "pid (comm) state ..." with utime and stime the 14th and 15th fields;
    // comm may hold spaces and parentheses, so count from the last ')'.
    const char* at = std::strrchr(text, ')');
    if (!at)
        return 0.0;
    unsigned long utime = 0;
    unsigned long stime = 0;
    if (std::sscanf(at + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime,
                    &stime) != 2) {
        return 0.0;
    }
    return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

std::string ExitStatus::describe() const {
    if (signaled) {
        const char* name = ::strsignal(signal);
        return "killed by signal " + std::to_string(signal) + " (" + (name ? name : "?") + ")";
    }
    return "exit code " + std::to_string(code);
}

namespace {

int openPidfd(pid_t pid) {
#ifdef SYS_pidfd_open
    const long fd = ::syscall(SYS_pidfd_open, pid, 0);
    return fd < 0 ? -1 : static_cast<int>(fd);
#else
    (void)pid;
    return -1;
#endif
}

/// Everything the child needs between clone() and exec, prepared by the
/// parent: the child may only make async-signal-safe calls (it shares the
/// parent's memory until it execs).
struct ChildSetup {
    const char* program = nullptr;  ///< a path: the PATH search is done before
    char* const* argv = nullptr;
    char* const* envp = nullptr;
    const char* workingDir = nullptr;  ///< nullptr: the parent's
    int stdinFd = -1;                  ///< -1: /dev/null
    int stdoutFd = -1;
    int stderrFd = -1;
    bool ownProcessGroup = true;
    pid_t parent = 0;
    int error = 0;  ///< errno of the step that failed, written by the child
    const char* failedStep = "";
};

#define FLYPATH_CHILD_CODE __attribute__((no_sanitize("address", "undefined")))

/// The child's way out: what failed goes to the parent (shared memory).
[[noreturn]] FLYPATH_CHILD_CODE void childFail(ChildSetup* setup, const char* step) {
    setup->error = errno;
    setup->failedStep = step;
    ::_exit(127);
}

/// The child's side: it dies with its parent, then gets its group, default
/// signal dispositions, an empty mask, its descriptors and folder, and execs.
/// Not instrumented: it runs on its own stack in the parent's memory, where
/// the sanitizers' bookkeeping would see another thread's stack.
FLYPATH_CHILD_CODE int childMain(void* argument) {
    auto* setup = static_cast<ChildSetup*>(argument);
    // SIGKILL when the parent dies, even by SIGKILL. A parent that died
    // before this call is seen in getppid(): the child was reparented.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0)
        childFail(setup, "prctl(PR_SET_PDEATHSIG)");
    if (::getppid() != setup->parent)
        ::_exit(127);
    if (setup->ownProcessGroup && ::setpgid(0, 0) != 0)
        childFail(setup, "setpgid");
    // Every handler back to its default (a handler of flypath's must never run
    // here), and the signals flypath handles or ignores too.
    struct sigaction defaults {};
    defaults.sa_handler = SIG_DFL;
    sigemptyset(&defaults.sa_mask);
    for (int sig = 1; sig < NSIG; ++sig) {
        struct sigaction current {};
        if (::sigaction(sig, nullptr, &current) != 0)
            continue;  // SIGKILL, SIGSTOP, the C library's own
        const bool handled = current.sa_handler != SIG_DFL && current.sa_handler != SIG_IGN;
        const bool reset =
            sig == SIGINT || sig == SIGTERM || sig == SIGPIPE || sig == SIGHUP || sig == SIGQUIT;
        if (handled || reset)
            ::sigaction(sig, &defaults, nullptr);
    }
    int in = setup->stdinFd;
    if (in < 0 && (in = ::open("/dev/null", O_RDONLY)) < 0)
        childFail(setup, "open /dev/null");
    if (::dup2(in, STDIN_FILENO) < 0 || ::dup2(setup->stdoutFd, STDOUT_FILENO) < 0 ||
        ::dup2(setup->stderrFd, STDERR_FILENO) < 0)
        childFail(setup, "dup2");
    if (setup->workingDir && ::chdir(setup->workingDir) != 0)
        childFail(setup, "chdir");
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve(setup->program, setup->argv, setup->envp);
    childFail(setup, "exec");
    return 127;
}

/// All signals blocked in the calling thread while alive: a signal that came
/// between clone() and the child's reset of its handlers would run flypath's
/// handler in the child.
class AllSignalsBlocked {
  public:
    AllSignalsBlocked() {
        sigset_t all;
        sigfillset(&all);
        ::pthread_sigmask(SIG_SETMASK, &all, &previous_);
    }
    ~AllSignalsBlocked() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
    AllSignalsBlocked(const AllSignalsBlocked&) = delete;
    AllSignalsBlocked& operator=(const AllSignalsBlocked&) = delete;

  private:
    sigset_t previous_;
};

/// Starts the child as glibc's posix_spawn does, with clone(CLONE_VM |
/// CLONE_VFORK) on a stack of its own: the parent waits until the child has
/// exec'd or failed. Returns the pid; setup.error is set when the child failed.
pid_t cloneChild(ChildSetup& setup) {
    constexpr size_t kStackSize = 256 * 1024;
    void* stack = ::mmap(nullptr, kStackSize, PROT_READ | PROT_WRITE,
                         MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
    if (stack == MAP_FAILED)
        return -1;
    pid_t pid;
    {
        const AllSignalsBlocked blocked;
        pid = ::clone(childMain, static_cast<char*>(stack) + kStackSize,
                      CLONE_VM | CLONE_VFORK | SIGCHLD, &setup);
    }
    const int cloneError = errno;
    ::munmap(stack, kStackSize);
    errno = cloneError;
    return pid;
}

}  // namespace

// clone(CLONE_VM | CLONE_VFORK) rather than fork + exec, as glibc's
// posix_spawn does: starting povray does not copy flypath's page tables
// (fork() of flypath with OpenImageIO's ~260 libraries mapped took 2-30 ms per
// child under strace on a busy machine). Not posix_spawn itself: it cannot
// ask for a parent-death signal, and a povray must not outlive a flypath
// killed with SIGKILL (it did, as an orphan, growing to 2.7 GB).
ChildProcess::ChildProcess(const Spec& spec) : ownGroup_(spec.ownProcessGroup) {
    if (spec.argv.empty())
        throw Error(ExitCode::IoError, "no program to run");
    const std::optional<fs::path> program = findOnPath(spec.argv[0]);
    if (!program) {
        throw Error(ExitCode::IoError,
                    "cannot run '" + spec.argv[0] + "': " + std::strerror(ENOENT));
    }
    // Absolute: the child changes folder before it execs.
    const std::string programPath = fs::absolute(*program).string();
    std::vector<char*> argv;
    for (const std::string& arg : spec.argv)
        argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);

    if (!spec.workingDir.empty()) {
        std::error_code ec;
        if (!fs::is_directory(spec.workingDir, ec)) {
            throw Error(ExitCode::IoError, "cannot enter '" + spec.workingDir.string() +
                                               "': " + (ec ? ec.message() : "not a folder"));
        }
    }
    // The files are opened here, so that failing to open one is an error of
    // its own. Every descriptor is CLOEXEC and closed on return; the ones the
    // object keeps are moved into it only once the child runs.
    const std::string outputFile =
        spec.outputFile.empty() ? std::string("/dev/null") : spec.outputFile.string();
    const UniqueFd output = spec.outputFile.empty()
                                ? UniqueFd(::open(outputFile.c_str(), O_WRONLY | O_CLOEXEC))
                                : openOutputFile(outputFile);
    if (!output.valid()) {
        throw Error(ExitCode::IoError, "cannot open '" + outputFile + "': " + std::strerror(errno));
    }
    UniqueFd input;  // the child's end of its stdin stream
    UniqueFd ours;   // the parent's end
    UniqueFd errors;
    if (spec.pipeInput) {
        // A socket rather than a pipe: send() with MSG_NOSIGNAL reports a
        // child that stopped reading as an error instead of raising SIGPIPE.
        int ends[2];
        if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
            throw Error(ExitCode::IoError, "cannot create the input stream for '" + spec.argv[0] +
                                               "': " + std::strerror(errno));
        }
        ours.reset(ends[0]);
        input.reset(ends[1]);
    }
    if (spec.captureStderr) {
        std::string name = (fs::temp_directory_path() / "flypath-stderr-XXXXXX").string();
        errors.reset(::mkostemp(name.data(), O_CLOEXEC));
        if (!errors.valid()) {
            throw Error(ExitCode::IoError, "cannot create a file for the messages of '" +
                                               spec.argv[0] + "': " + std::strerror(errno));
        }
        ::unlink(name.c_str());  // anonymous: gone with the descriptor
    }

    ChildSetup setup;
    setup.program = programPath.c_str();
    setup.argv = argv.data();
    setup.envp = environ;
    setup.workingDir = spec.workingDir.empty() ? nullptr : spec.workingDir.c_str();
    setup.stdinFd = input.get();
    setup.stdoutFd = output.get();
    setup.stderrFd = spec.captureStderr ? errors.get() : output.get();
    setup.ownProcessGroup = spec.ownProcessGroup;
    setup.parent = ::getpid();
    const pid_t pid = cloneChild(setup);
    if (pid < 0) {
        throw Error(ExitCode::IoError,
                    "cannot start '" + spec.argv[0] + "': " + std::strerror(errno));
    }
    if (setup.error != 0) {
        int ignored = 0;
        while (::waitpid(pid, &ignored, 0) < 0 && errno == EINTR) {
        }
        throw Error(ExitCode::IoError, "cannot run '" + spec.argv[0] +
                                           "': " + std::strerror(setup.error) + " (" +
                                           setup.failedStep + ")");
    }
    pid_ = pid;
    noteChildProcess(pid_, spec.ownProcessGroup);  // for a forced end (core/interrupt_cleanup.h)
    pidfd_.reset(openPidfd(pid_));
    inputFd_ = std::move(ours);
    stderrFd_ = std::move(errors);
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0 && !finished_)
        stop(std::chrono::milliseconds(0));
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      pidfd_(std::move(other.pidfd_)),
      inputFd_(std::move(other.inputFd_)),
      stderrFd_(std::move(other.stderrFd_)),
      ownGroup_(other.ownGroup_),
      finished_(other.finished_),
      status_(other.status_) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        if (pid_ > 0 && !finished_)
            stop(std::chrono::milliseconds(0));
        pid_ = std::exchange(other.pid_, -1);
        pidfd_ = std::move(other.pidfd_);
        inputFd_ = std::move(other.inputFd_);
        stderrFd_ = std::move(other.stderrFd_);
        ownGroup_ = other.ownGroup_;
        finished_ = other.finished_;
        status_ = other.status_;
    }
    return *this;
}

bool ChildProcess::writeInput(const void* data, std::size_t size) {
    const char* bytes = static_cast<const char*>(data);
    std::size_t sent = 0;
    while (sent < size) {
        if (!inputFd_.valid())
            return false;
        const ssize_t n = ::send(inputFd_.get(), bytes + sent, size - sent, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        sent += static_cast<std::size_t>(n);
    }
    return true;
}

void ChildProcess::closeInput() {
    inputFd_.reset();
}

std::string ChildProcess::capturedStderr() const {
    std::string text;
    if (!stderrFd_.valid())
        return text;
    char buffer[4096];
    off_t at = 0;
    ssize_t n;
    while ((n = ::pread(stderrFd_.get(), buffer, sizeof buffer, at)) > 0) {
        text.append(buffer, static_cast<std::size_t>(n));
        at += n;
    }
    return text;
}

namespace {

bool reap(pid_t pid, int options, ExitStatus& status) {
    int raw = 0;
    rusage usage{};
    pid_t got;
    do {
        got = ::wait4(pid, &raw, options, &usage);
    } while (got < 0 && errno == EINTR);
    if (got == 0)
        return false;
    if (got < 0) {  // already reaped elsewhere (ECHILD): treat as gone
        status.signaled = false;
        status.code = -1;
        return true;
    }
    status.signaled = WIFSIGNALED(raw);
    status.signal = status.signaled ? WTERMSIG(raw) : 0;
    status.code = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    status.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    return true;
}

}  // namespace

bool ChildProcess::tryWait() {
    if (finished_ || pid_ <= 0)
        return true;
    finished_ = reap(pid_, WNOHANG, status_);
    if (finished_)
        forgetChildProcess(pid_);
    return finished_;
}

void ChildProcess::wait() {
    if (finished_ || pid_ <= 0)
        return;
    finished_ = reap(pid_, 0, status_);
    if (finished_)
        forgetChildProcess(pid_);
}

void ChildProcess::signal(int sig) {
    if (finished_ || pid_ <= 0)
        return;
    // The group reaches anything the child started (a shell's commands).
    if (!ownGroup_ || ::kill(-pid_, sig) != 0)
        ::kill(pid_, sig);
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
    stopChildren({this}, grace);
}

bool waitForChildren(const std::vector<ChildProcess*>& children, Clock::time_point deadline) {
    for (;;) {
        std::vector<pollfd> fds;
        bool unpollable = false;
        for (ChildProcess* child : children) {
            if (child->tryWait())
                continue;
            if (child->exitFd() >= 0) {
                fds.push_back({child->exitFd(), POLLIN, 0});
            } else {
                unpollable = true;
            }
        }
        if (fds.empty() && !unpollable)
            return true;
        const Clock::time_point now = Clock::now();
        if (now >= deadline)
            return false;
        auto wait = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
        if (unpollable)  // no pidfd: look again every 10 ms
            wait = std::min(wait, std::chrono::milliseconds(10));
        // A signal (EINTR) only means looking again.
        ::poll(fds.data(), static_cast<nfds_t>(fds.size()), static_cast<int>(wait.count()));
    }
}

void stopChildren(const std::vector<ChildProcess*>& children, std::chrono::milliseconds grace) {
    for (ChildProcess* child : children)
        child->signal(SIGTERM);
    if (waitForChildren(children, Clock::now() + grace))
        return;
    for (ChildProcess* child : children)
        child->signal(SIGKILL);
    for (ChildProcess* child : children)
        child->wait();
}

bool waitOrStopChildren(const std::vector<ChildProcess*>& children,
                        const std::function<bool()>& interrupted, std::chrono::milliseconds grace) {
    while (!waitForChildren(children, Clock::now() + std::chrono::milliseconds(100))) {
        if (interrupted && interrupted()) {
            stopChildren(children, grace);
            return false;
        }
    }
    return true;
}

}  // namespace flypath
