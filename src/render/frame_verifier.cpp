#include "render/frame_verifier.h"

#include <string>
#include <utility>

namespace flypath {

FrameVerifier::FrameVerifier(const OutputLayout& layout, FrameCheck check, int width, int height,
                             bool full)
    : layout_(layout),
      check_(std::move(check)),
      width_(width),
      height_(height),
      full_(full),
      frames_(openStampFolder(layout.framesDir())) {}

VerifiedFrame FrameVerifier::verify(int frame, const ManifestEntry* entry) const {
    VerifiedFrame result;
    const std::string name = layout_.naming().stem(frame) + ".png";
    const std::optional<FileStamp> stamp = fileStampAt(frames_.get(), name.c_str());
    if (!stamp)
        return result;  // missing (or not a regular file: the check would refuse it too)
    if (!full_ && entry && entry->stamp && *entry->stamp == *stamp) {
        result.whole = true;
        result.stamp = stamp;
        return result;
    }
    result.decoded = true;
    result.whole = check_(layout_.framesDir() / name, width_, height_);
    if (result.whole) {
        // Stamped again: a file that changed while it was read gets no stamp.
        const std::optional<FileStamp> after = fileStampAt(frames_.get(), name.c_str());
        if (after && *after == *stamp)
            result.stamp = stamp;
    }
    return result;
}

std::optional<FileStamp> acceptedStamp(const std::optional<FileStamp>& beforeCheck,
                                       const std::filesystem::path& image) {
    if (!beforeCheck)
        return std::nullopt;
    const std::optional<FileStamp> now = fileStamp(image);
    if (!now || *now != *beforeCheck)
        return std::nullopt;
    return now;
}

}  // namespace flypath
