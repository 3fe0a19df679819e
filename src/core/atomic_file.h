#pragma once
/// Writing files so that a reader (or a crash) never sees half of one.

#include <filesystem>
#include <string>

namespace flypath {

/// Writes `text` to `file` through a temporary name in the same folder and a
/// rename, so the file holds either the old or the new content. Leaves the
/// file untouched (mtime included) when it already holds exactly `text`.
/// Creates missing parent folders. Throws Error(IoError) naming the path.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

/// The whole content of a file. Throws Error(IoError) naming the path when it
/// cannot be read.
std::string readWholeFile(const std::filesystem::path& file);

}  // namespace flypath
