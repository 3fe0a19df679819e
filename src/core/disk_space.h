#pragma once
/// Telling a full disk from other failures. A program that runs out of space
/// does not always say so: POV-Ray 3.7 prints only "Cannot access data in
/// file." and "Render failed" (measured on a full tmpfs), and tries again
/// would fail the same way.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace flypath {

/// Whether `bytes` more can be written into `dir` now: writes (and fsyncs)
/// a probe file of that size under a temporary name there, and removes it.
/// Returns the reason when the file system refuses it for lack of room
/// (ENOSPC "No space left on device", EDQUOT "Disk quota exceeded"), else
/// nothing (there is room, or the probe failed for another reason).
std::optional<std::string> outOfSpaceReason(const std::filesystem::path& dir, std::uintmax_t bytes);

/// True when `errorNumber` means that a file system is out of room.
bool isOutOfSpace(int errorNumber);

}  // namespace flypath
