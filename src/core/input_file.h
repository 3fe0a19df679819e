#pragma once
/// Reading a file whole or in pieces, the one way flypath reads files: only a
/// regular file (opened without blocking, then fstat), only up to a size limit,
/// every read checked, so that /dev/zero, a FIFO or a huge file is a clear error
/// instead of a read that never ends or runs out of memory, and a failed read is
/// never taken for a short file.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/unique_fd.h"

namespace flypath {

/// What a whole-file read keeps in memory unless the caller says otherwise.
constexpr std::uintmax_t kDefaultMaxFileBytes = std::uintmax_t{256} * 1024 * 1024;

/// Why a file could not be read.
struct FileProblem {
    enum class Kind { None, Missing, Directory, Special, TooLarge, Unreadable };
    Kind kind = Kind::None;
    /// "does not exist", "is a directory", "is not a regular file (a pipe)",
    /// "is N bytes, more than the limit of 64 MiB", "cannot be read: <errno text>",
    /// "changed size while being read".
    std::string reason;
};

/// `file` opened for reading when it is a regular file (or a link to one):
/// O_NONBLOCK, so that a FIFO without a writer or a device never makes open()
/// wait, then fstat. Otherwise an invalid descriptor and `problem` says why.
/// `size` receives the file's size.
UniqueFd openRegularFile(const std::filesystem::path& file, FileProblem& problem,
                         std::uintmax_t* size = nullptr);

/// The whole content of `file`, a regular file of at most `maxBytes` bytes, or
/// nothing and `problem` says why.
std::optional<std::string> readRegularFile(const std::filesystem::path& file,
                                           std::uintmax_t maxBytes, FileProblem& problem);

/// Reads `file` (a regular file, any size) in pieces: `start` gets its size
/// (fstat's) once it is open, then `consume` each piece, for streaming hashes of
/// large files. False, and `problem` says why, when it cannot be opened, a read
/// fails, or fewer or more bytes come than fstat said.
bool readRegularFileInPieces(const std::filesystem::path& file,
                             const std::function<void(std::uintmax_t size)>& start,
                             const std::function<void(std::string_view)>& consume,
                             FileProblem& problem);

/// The whole content of `file` when it is a regular file (or a link to one) of
/// at most `maxBytes` bytes. Otherwise throws Error(BadInput) whose message is
/// `what` followed by FileProblem::reason. Never blocks on a FIFO or device.
std::string readInputFile(const std::filesystem::path& file, const std::string& what,
                          std::uintmax_t maxBytes);

}  // namespace flypath
