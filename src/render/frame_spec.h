#pragma once
/// Frame selections as render farms and compositors write them (`--frames`),
/// ranges of frames, and image sizes (`--size`).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace flypath {

/// Parses `0-99`, `0-99x2` (every second frame), `5,9,20-30`: comma-separated
/// items, each a frame `N`, a range `A-B` (inclusive, A <= B) or a stepped
/// range `A-BxS` (S >= 1). Frames are 0-based. A range that starts at a frame
/// of the path and ends past its last frame is cut there, so that a farm's
/// generator can hand out fixed chunks (`40-49` of a 45-frame path is 40-44);
/// `cut`, when given, then receives a note naming the items cut. A single
/// frame, or a range that starts, past the last frame is an error. Returns the
/// selected frames sorted and without duplicates. Throws Error(BadInput) with
/// a message naming the offending item.
std::vector<int> parseFrameSpec(std::string_view spec, int frameCount, std::string* cut = nullptr);

/// How many chunks of `chunkSize` (>= 1) frames `frameCount` frames make: the
/// last one may be shorter.
int chunkCount(std::size_t frameCount, int chunkSize);

/// The `chunkIndex`-th run of `chunkSize` consecutive entries of `selection`
/// (0-based; the last run cut short), as `flypath render --chunk-size N
/// --chunk-index K` renders it; empty when the index is past the end.
std::vector<int> frameChunk(const std::vector<int>& selection, int chunkSize, int chunkIndex);

/// Parses `--size WxH` (e.g. `320x240`): two whole numbers >= 1 whose product
/// is at most PathLimits::maxPixels. Throws Error(BadInput) naming the text.
void parseImageSize(std::string_view text, int& width, int& height);

/// Consecutive frame numbers `first` .. `last`, both included.
struct FrameRange {
    int first = 0;
    int last = 0;
    bool operator==(const FrameRange& o) const { return first == o.first && last == o.last; }
};

/// How many frames `ranges` hold in all.
long long countFrames(const std::vector<FrameRange>& ranges);

/// `3-7, 12, 20-99`: at most `maxShown` ranges, then `, ...`.
std::string describeFrameRanges(const std::vector<FrameRange>& ranges, std::size_t maxShown);

/// Runs of consecutive numbers in `frames` (sorted, no duplicates): 0,1,2,5 ->
/// 0-2, 5.
std::vector<FrameRange> frameRanges(const std::vector<int>& frames);

/// A frame spec that parseFrameSpec reads back as `frames` (sorted, distinct):
/// runs with one step as `A-BxS` (`A-B` for step 1), the rest as single
/// frames, e.g. `0-96x4`, `0-9,20-29`, `3,7`. Empty for no frames. The one
/// writer of `--frames` specs: the manifest's selection and the rerun hint
/// after failed frames.
std::string formatFrameSpec(const std::vector<int>& frames);

/// Every frame 0 .. frameCount-1.
std::vector<int> allFrames(int frameCount);

}  // namespace flypath
