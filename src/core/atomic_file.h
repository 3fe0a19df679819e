#pragma once
/// Writing files so that a reader (or a crash) never sees half of one, and
/// reading them whole.

#include <filesystem>
#include <optional>
#include <string>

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

/// The whole content of a file. Throws Error(IoError) naming the path when it
/// cannot be read.
std::string readWholeFile(const std::filesystem::path& file);

/// The whole content of a file, or nothing when it cannot be opened (missing,
/// no permission): for readers to whom an absent file is no error.
std::optional<std::string> tryReadWholeFile(const std::filesystem::path& file);

/// The name `file` is written under before the rename that puts it in place:
/// `FILE.tmp-PID` (writeFileAtomically). The pid keeps concurrent writers
/// (two runs into one folder) apart and tells a later run whether the writer
/// is still alive (isStaleTemporary).
std::filesystem::path temporaryFileFor(const std::filesystem::path& file);

/// The same with the extension kept last, `NAME.tmp-PID.EXT`, for programs
/// that choose a file's format by its extension (povray's +O).
std::filesystem::path temporaryFileKeepingExtension(const std::filesystem::path& file);

/// True when `file` is named as a temporary (`.tmp-PID` anywhere in its
/// name) of another process that no longer exists: a run killed with SIGKILL,
/// or a crash. A live process's temporaries, and this process's, are not.
bool isStaleTemporary(const std::filesystem::path& file);

/// True when `file` is named as a temporary of this process.
bool isOwnTemporary(const std::filesystem::path& file);

}  // namespace flypath
