#include "core/interrupt_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>

namespace flypath {

namespace {

// Everything the handler reads: fixed arrays written before they are published
// (the count, an atomic), so that the handler never sees half an entry.
constexpr int kMaxFolders = 64;
constexpr int kMaxChildren = 512;
char gFolders[kMaxFolders][PATH_MAX];
std::atomic<int> gFolderCount{0};
std::mutex gFolderMutex;  // registration only, never the handler
// A private folder of this process (import's), removed whole at a forced end; "" for none.
char gScratch[PATH_MAX];
std::atomic<bool> gScratchSet{false};
std::atomic<pid_t> gChildren[kMaxChildren];
std::atomic<bool> gChildGroup[kMaxChildren];

volatile std::sig_atomic_t gInstalled = 0;
volatile std::sig_atomic_t gLastSignal = 0;
volatile std::sig_atomic_t gPipe = -1;
volatile std::sig_atomic_t gGraceStarted = 0;
char gNeedle[32];  // ".tmp-PID-", what this process's temporaries hold
char gDirents[1 << 16];

bool contains(const char* name, const char* needle) {
    return std::strstr(name, needle) != nullptr;  // async-signal-safe in glibc: no allocation
}

/// Removes the entries of `folder` whose name holds `needle`, or all of them (one
/// level: "." and ".." aside) when `needle` is null.
void removeEntries(const char* folder, const char* needle) {
    const int fd = ::open(folder, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return;
    // getdents64 rather than readdir, which allocates.
    while (true) {
        const long n = ::syscall(SYS_getdents64, fd, gDirents, sizeof gDirents);
        if (n <= 0)
            break;
        for (long at = 0; at < n;) {
            struct Entry {  // struct linux_dirent64
                std::uint64_t ino;
                std::int64_t off;
                unsigned short reclen;
                unsigned char type;
                char name[1];
            };
            const Entry* entry = reinterpret_cast<const Entry*>(gDirents + at);
            const bool dots =
                std::strcmp(entry->name, ".") == 0 || std::strcmp(entry->name, "..") == 0;
            if (needle ? contains(entry->name, needle) : !dots)
                ::unlinkat(fd, entry->name, 0);
            at += entry->reclen;
        }
    }
    ::close(fd);
}

/// The forced end: async-signal-safe calls only.
[[noreturn]] void endNow(int signal) {
    for (auto& child : gChildren) {
        const pid_t pid = child.load();
        if (pid > 0)
            ::kill(gChildGroup[&child - gChildren].load() ? -pid : pid, SIGKILL);
    }
    const int folders = gFolderCount.load(std::memory_order_acquire);
    for (int i = 0; i < folders; ++i)
        removeEntries(gFolders[i], gNeedle);
    if (gScratchSet.load(std::memory_order_acquire)) {
        removeEntries(gScratch, nullptr);
        ::rmdir(gScratch);
    }
    struct sigaction fallback {};
    fallback.sa_handler = SIG_DFL;
    sigemptyset(&fallback.sa_mask);
    ::sigaction(signal, &fallback, nullptr);
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, signal);
    ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    ::raise(signal);
    ::_exit(128 + signal);
}

extern "C" void onGraceOver(int) {
    endNow(gLastSignal ? gLastSignal : SIGTERM);
}

}  // namespace

extern "C" void flypathOnInterrupt(int signal) {
    const int savedErrno = errno;
    const bool second = gLastSignal != 0;
    gLastSignal = signal;
    if (gPipe >= 0) {
        const unsigned char byte = static_cast<unsigned char>(signal);
        ssize_t ignored = ::write(gPipe, &byte, 1);
        (void)ignored;
    }
    if (gInstalled) {
        if (gPipe < 0 || (second && gGraceStarted))
            endNow(signal);
        if (!gGraceStarted) {
            gGraceStarted = 1;
            ::alarm(kInterruptGraceSeconds);
        }
    }
    errno = savedErrno;
}

void installInterruptHandling() {
    std::snprintf(gNeedle, sizeof gNeedle, ".tmp-%ld-", static_cast<long>(::getpid()));
    struct sigaction action {};
    action.sa_handler = flypathOnInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    struct sigaction grace {};
    grace.sa_handler = onGraceOver;
    sigemptyset(&grace.sa_mask);
    ::sigaction(SIGALRM, &grace, nullptr);
    gInstalled = 1;
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
}

bool interruptHandlingInstalled() {
    return gInstalled != 0;
}

int receivedInterrupt() {
    return gLastSignal;
}

void setInterruptPipe(int writeFd) {
    gPipe = writeFd;
}

void noteTemporaryFolder(const std::filesystem::path& folder) {
    std::error_code ec;
    const std::string text = std::filesystem::absolute(folder, ec).lexically_normal().string();
    if (ec || text.empty() || text.size() >= PATH_MAX)
        return;
    const std::lock_guard<std::mutex> lock(gFolderMutex);
    const int count = gFolderCount.load(std::memory_order_relaxed);
    for (int i = 0; i < count; ++i) {
        if (text == gFolders[i])
            return;
    }
    if (count == kMaxFolders)
        return;  // more folders than any command writes: the rest are not swept
    std::memcpy(gFolders[count], text.c_str(), text.size() + 1);
    gFolderCount.store(count + 1, std::memory_order_release);
}

void noteScratchFolder(const std::filesystem::path& folder) {
    const std::string text = folder.string();
    if (text.empty() || text.size() >= PATH_MAX || !folder.is_absolute())
        return;
    gScratchSet.store(false, std::memory_order_release);
    std::memcpy(gScratch, text.c_str(), text.size() + 1);
    gScratchSet.store(true, std::memory_order_release);
}

void forgetScratchFolder() {
    gScratchSet.store(false, std::memory_order_release);
}

void noteChildProcess(pid_t pid, bool ownGroup) {
    for (int i = 0; i < kMaxChildren; ++i) {
        pid_t expected = 0;
        if (gChildren[i].load() == 0 && gChildren[i].compare_exchange_strong(expected, pid)) {
            gChildGroup[i].store(ownGroup);
            return;
        }
    }
}

void forgetChildProcess(pid_t pid) {
    for (auto& child : gChildren) {
        pid_t expected = pid;
        if (child.compare_exchange_strong(expected, 0))
            return;
    }
}

}  // namespace flypath
