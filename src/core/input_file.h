#pragma once
/// Reading an input file that a user names (a path file): only a regular file,
/// only up to a size limit, so that /dev/zero, a FIFO or a huge file is a clear
/// error instead of a read that never ends.

#include <cstdint>
#include <filesystem>
#include <string>

namespace flypath {

/// The whole content of `file` when it is a regular file (or a link to one) of
/// at most `maxBytes` bytes. Otherwise throws Error(BadInput) whose message is
/// `what` followed by the reason: "does not exist", "is a directory", "is not
/// a regular file (a character device)", "is N bytes, more than the limit of
/// ...", or "cannot be read: <errno text>". Never blocks on a FIFO or device.
std::string readInputFile(const std::filesystem::path& file, const std::string& what,
                          std::uintmax_t maxBytes);

}  // namespace flypath
