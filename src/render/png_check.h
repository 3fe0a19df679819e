#pragma once
/// The runner's own frame check: a PNG read with libpng, without
/// OpenImageIO (whose ~260 shared libraries cost 0.35 CPU-s to load, more
/// than the frames of a short run).

#include <filesystem>

namespace flypath {

/// True when `file` is a complete PNG of `width` x `height`: the signature,
/// every chunk's CRC (critical and ancillary alike), every row decoded (zlib's
/// Adler-32 included), the IEND chunk present and nothing after it. A missing,
/// short, corrupted or wrong-size file is false, never an error; so is one
/// over 1 GiB. The default RenderOptions::frameCheck.
bool pngIsWhole(const std::filesystem::path& file, int width, int height);

}  // namespace flypath
