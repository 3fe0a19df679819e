#pragma once
/// MP4 (H.264, yuv420p) by piping raw RGB frames into an `ffmpeg` child
/// process. ffmpeg is looked up on PATH when a writer is made, so a machine
/// without it gets a clear error (with the install command) instead of a
/// broken file.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "core/child_process.h"
#include "image/sequence_types.h"

namespace flypath {

/// findOnPath("ffmpeg").
std::optional<std::filesystem::path> findFfmpeg();

/// The message for a machine without ffmpeg, with the install command.
std::string ffmpegMissingMessage();

/// Runs ffmpeg with `argv` to its end, its stderr captured into `messages`
/// (the last 2000 characters). While it runs `interrupted` is asked every
/// 100 ms; once it is true, ffmpeg is stopped, `cleanUp` runs and
/// Error(Interrupted) is thrown. `workingDir`: where it runs (empty: here).
ExitStatus runFfmpeg(const std::vector<std::string>& argv, const std::function<bool()>& interrupted,
                     std::string& messages, const std::function<void()>& cleanUp,
                     const std::filesystem::path& workingDir = {});

/// True when `file` is a whole MP4 as flypath writes it: its top-level boxes
/// cover the file exactly, and `ftyp`, `moov` (before `mdat`: +faststart)
/// and `mdat` are there. A short file (a full disk) fails this.
bool mp4IsComplete(const std::filesystem::path& file);

/// Writes an MP4 with ffmpeg:
///   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -crf CRF
///          -vf scale=out_color_matrix=bt709:out_range=tv -pix_fmt yuv420p
///          -colorspace bt709 -color_primaries bt709 -color_trc bt709 -color_range tv
///          -movflags +faststart
/// (BT.709 conversion and tags, as players assume for HD; the index first, so
/// that playback starts before the whole file has arrived).
/// yuv420p needs even sizes: an odd width or height is padded by repeating the
/// last column or row. The frames go through a socket with MSG_NOSIGNAL, so an
/// ffmpeg that dies early is an error with its exit status and last messages,
/// never a SIGPIPE. The file appears under its name only when ffmpeg exited 0,
/// the file is on disk (fsync) and whole (mp4IsComplete); destroying an
/// unfinished writer stops ffmpeg and removes the temporary.
class VideoWriter {
  public:
    /// Throws Error(ToolMissing) when ffmpeg is not on PATH.
    VideoWriter(std::filesystem::path file, int width, int height, double fps,
                int crf = kDefaultCrf);
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    /// Sends one RGB frame of the constructor's size.
    void append(const OIIO::ImageBuf& frame);
    /// Ends the stream, waits for ffmpeg, checks its exit status and renames
    /// the file into place. Throws Error(IoError) with ffmpeg's messages;
    /// Error(Interrupted) when `interrupted` turns true while ffmpeg finishes
    /// (ffmpeg stopped, the temporary removed).
    void finish(const std::function<bool()>& interrupted = {});

    int framesWritten() const { return frames_; }
    int encodedWidth() const { return encodedWidth_; }
    int encodedHeight() const { return encodedHeight_; }

  private:
    void stopChild();
    /// ffmpeg has exited: its status and last messages, for an error.
    std::string childFailure();

    std::filesystem::path file_;
    std::filesystem::path temporary_;
    int width_, height_, encodedWidth_, encodedHeight_;
    int frames_ = 0;
    /// ffmpeg, reading frames on its stdin, its stderr captured; empty once
    /// finished or stopped.
    std::optional<ChildProcess> child_;
    std::vector<unsigned char> row_;
};

}  // namespace flypath
