#pragma once
/// SIGINT and SIGTERM, for every command: whatever flypath is doing (blocked in a
/// system call that restarts, busy in a computation, inside a library), it ends
/// within a few seconds of the signal, its children stopped and its temporaries
/// removed (issue 22; docs/rendering.md, "Reliability").
///
/// One handler for the process, the only global state outside the renderer's
/// self-pipe, because a signal handler can reach nothing else. It records the
/// signal and, when a command stops on its own (render/interrupt_signals.h: a poll
/// loop waits on a self-pipe), writes it there and gives the command
/// kInterruptGraceSeconds to stop; otherwise, or after that, or at a second
/// signal, it ends the process itself, in the handler (async-signal-safe calls
/// only): SIGKILL to every child's process group still registered, every file of
/// this process's temporaries' form (`.tmp-PID-`, core/atomic_file.h) removed from
/// every folder one was named in, a private scratch folder removed whole
/// (noteScratchFolder), and death by the signal itself (the shell sees
/// 130 for SIGINT, 143 for SIGTERM).

#include <sys/types.h>

#include <filesystem>

namespace flypath {

/// How long a command that stops on its own gets after a signal.
constexpr unsigned kInterruptGraceSeconds = 2;

/// Installs the process's handler for SIGINT and SIGTERM, ending the process as
/// above (main calls it first). Without it (a test binary calling the library),
/// a signal is only recorded and passed to the active self-pipe, as before.
void installInterruptHandling();

/// The last SIGINT or SIGTERM received (0: none): what `Interrupted` exits with.
int receivedInterrupt();

/// The self-pipe of a command that stops on its own (-1: none): while set, a
/// signal is written to it and the command gets its grace.
void setInterruptPipe(int writeFd);

/// True when installInterruptHandling has installed the handler.
bool interruptHandlingInstalled();

/// The handler itself, for InterruptSignals to install where main did not.
extern "C" void flypathOnInterrupt(int signal);

/// Remembers `folder` as one where this process names temporaries
/// (temporaryFileFor): swept at a forced end. Cheap after the first call per folder.
void noteTemporaryFolder(const std::filesystem::path& folder);

/// A private folder of this process (absolute; one at a time: import's scratch folder,
/// whose files are its own) that a forced end removes with its files, and forgotten
/// once the folder is gone.
void noteScratchFolder(const std::filesystem::path& folder);
void forgetScratchFolder();

/// A child (its process group when `ownGroup`) for a forced end to SIGKILL; and
/// forgotten once reaped.
void noteChildProcess(pid_t pid, bool ownGroup);
void forgetChildProcess(pid_t pid);

}  // namespace flypath
