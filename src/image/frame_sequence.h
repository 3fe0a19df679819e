#pragma once
/// Numbered frame images on disk (`frame_NNNN.png`) and reading them one at a
/// time. Sequences are always an explicit, numerically sorted list of files:
/// nothing here expands wildcards.

#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "render/frame_spec.h"
#include "render/output_layout.h"  // FrameFile, scanFrames

namespace flypath {

/// `frame_0007.png` for frame 7 (at least 4 digits, more when needed).
std::string frameFileName(int frame);

/// The gaps between the first and the last frame of `frames` (sorted by
/// number), one range per gap however long: memory grows with the number of
/// files, never with the frame numbers.
std::vector<FrameRange> missingFrames(const std::vector<FrameFile>& frames);

/// `count` indices spread evenly over 0 .. total-1, first and last included
/// (all of them when total <= count).
std::vector<int> evenlySpacedIndices(int total, int count);

/// True when `file` is a complete image of `width` x `height`: a PNG that
/// ends with its IEND chunk, opens, has that size, and whose every pixel
/// decodes. A missing or broken file is `false`, never an error.
bool imageReadsBack(const std::filesystem::path& file, int width, int height);

/// Reads one image as 8-bit RGB (alpha dropped, grey replicated) into memory
/// owned by the ImageBuf, bypassing OpenImageIO's shared image cache so that
/// nothing stays resident after the buffer is gone. Throws Error(IoError).
OIIO::ImageBuf readRgbImage(const std::filesystem::path& file);

/// Writes `image` to `file` through a temporary name in the same folder and a
/// rename, so that `file` is either the old one or complete. The format comes
/// from `file`'s extension. Throws Error(IoError).
void writeImageAtomically(const OIIO::ImageBuf& image, const std::filesystem::path& file);

/// Writes `text` to `file` the same way (temporary, then rename).
void writeTextAtomically(const std::filesystem::path& file, const std::string& text);

/// A temporary name next to `file` for writing it atomically
/// (`.name.tmp-<pid>` in the same folder, the extension kept last).
std::filesystem::path temporarySibling(const std::filesystem::path& file);

}  // namespace flypath
