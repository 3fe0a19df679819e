#pragma once
/// Writing files so that a reader (or a crash) never sees half of one, and
/// reading them whole.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/input_file.h"

namespace flypath {

/// Writes `text` to `file` through a temporary name in the same folder and a
/// rename, so the file holds either the old or the new content. Leaves the
/// file untouched (mtime included) when it already holds exactly `text`.
/// Creates missing parent folders. Throws Error(IoError) naming the path.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

/// Flushes `file` to the disk (fsync): a full disk or a failing device shows
/// here at the latest, before a rename could put a short file in place.
/// Throws Error(IoError) naming the file and the reason ("No space left on
/// device").
void syncFile(const std::filesystem::path& file);

/// The whole content of a regular file of at most `maxBytes` bytes, read as
/// core/input_file.h reads (never blocking on a FIFO or device). Throws
/// Error(IoError) "'FILE' REASON" (FileProblem::reason) when it cannot be read.
std::string readWholeFile(const std::filesystem::path& file,
                          std::uintmax_t maxBytes = kDefaultMaxFileBytes);

/// The same, or nothing when it cannot be read whole (missing, no permission, not a
/// regular file, larger than `maxBytes`, a failed read): for readers to whom such a
/// file is no file.
std::optional<std::string> tryReadWholeFile(const std::filesystem::path& file,
                                            std::uintmax_t maxBytes = kDefaultMaxFileBytes);

/// The name `file` is written under before the rename that puts it in place:
/// `FILE.tmp-PID-MACHINE` (writeFileAtomically), MACHINE being
/// processMachineId(). Together they keep concurrent writers (two runs into
/// one folder, on one node or several) apart and let a later run tell
/// whether the writer is provably gone (isStaleTemporary).
std::filesystem::path temporaryFileFor(const std::filesystem::path& file);

/// The same with the extension kept last, `NAME.tmp-PID-MACHINE.EXT`, for
/// programs that choose a file's format by its extension (povray's +O).
std::filesystem::path temporaryFileKeepingExtension(const std::filesystem::path& file);

/// 12 hex digits naming where this process's pid means something: a hash of
/// the host name, the kernel's boot id and the pid namespace. A pid from
/// another node, another boot or another pid namespace (a container,
/// `unshare -p`) gets another id, so nobody takes it for one of its own.
const std::string& processMachineId();

/// The last part of `file` as filename() has it (for a path that does not end in
/// `/`), without building a path: frames/ of a million-frame OUTDIR is scanned for
/// temporaries at every run (issue 22).
std::string_view lastPartOf(const std::filesystem::path& file);

/// True when `file` is named as a temporary (`.tmp-PID-MACHINE` anywhere in
/// its name) that is provably stale: written on this machine id (same host,
/// boot and pid namespace) by a process that no longer exists (kill(pid, 0)
/// fails with ESRCH): a run killed with SIGKILL, or a crash. Another
/// machine's temporaries, a live process's, this process's and names in the
/// old `.tmp-PID` form (whose machine is unknown) are never stale.
bool isStaleTemporary(const std::filesystem::path& file);

/// True when `file` is named as a temporary of this process.
bool isOwnTemporary(const std::filesystem::path& file);

}  // namespace flypath
