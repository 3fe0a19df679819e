#include "image_commands/assemble_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/messages.h"
#include "core/number_format.h"
#include "image/frame_sequence.h"
#include "image/gif_writer.h"
#include "image/sequence_assembler.h"
#include "render/interrupt_signals.h"
#include "render/manifest.h"
#include "render/output_folder.h"
#include "render/output_layout.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// Assembly's progress on the error stream: a redrawn bar on a terminal
/// (frames read, then each output being finished), else one line per step.
class AssembleProgress {
  public:
    AssembleProgress(ProgressStyle style, std::ostream& err) : style_(style), err_(err) {}
    ~AssembleProgress() { endLine(); }

    void begin(int frames, const std::string& outputs) {
        total_ = frames;
        outputs_ = outputs;
        if (style_ == ProgressStyle::Lines) {
            err_ << "assembling " << frames << (frames == 1 ? " frame" : " frames") << " into "
                 << outputs << '\n';
            err_.flush();
        }
        draw(true);
    }
    void frameAdded(int done) {
        done_ = done;
        draw(done == total_);
    }
    void step(const std::string& what) {
        step_ = what;
        if (style_ == ProgressStyle::Lines) {
            err_ << "assembling: finishing the " << what << '\n';
            err_.flush();
        }
        draw(true);
    }
    /// Ends the bar's line (before anything else is printed).
    void endLine() {
        if (shown_) {
            err_ << '\n';
            err_.flush();
            shown_ = false;
        }
    }

  private:
    void draw(bool force) {
        if (style_ != ProgressStyle::Bar)
            return;
        const auto now = std::chrono::steady_clock::now();
        if (!force && now - lastDraw_ < std::chrono::milliseconds(250))
            return;
        lastDraw_ = now;
        constexpr int kWidth = 30;
        const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(kWidth, '-');
        err_ << "\rassembling [" << bar << "] " << done_ << '/' << total_ << " frames";
        if (!step_.empty())
            err_ << "  finishing the " << step_;
        else
            err_ << "  (" << outputs_ << ")";
        err_ << "\033[K";
        err_.flush();
        shown_ = true;
    }

    ProgressStyle style_;
    std::ostream& err_;
    int total_ = 0;
    int done_ = 0;
    std::string outputs_;
    std::string step_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point lastDraw_;
};

std::string frameCount(long long n, const char* what = "frame") {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

/// Which files of frames/ to assemble, and at which rate.
struct FrameChoice {
    std::vector<FrameFile> frames;  ///< numbered by the path's frame (0-based)
    std::vector<FrameRange> missing, notSelected, beyondPath;
    double fps = 24.0;       ///< playback
    double labelFps = 24.0;  ///< frame numbers to times
    double startTime = 0.0;
    int step = 1;  ///< the selection's stride
    int frameCount = 0;
    std::string selection;
};

/// With a record: the frames of its path and selection.
FrameChoice chooseRecorded(const std::vector<FrameFile>& files, const RenderRecord& record,
                           const AssembleOptions& options) {
    FrameChoice choice;
    const std::vector<int> selected = selectedFrames(record);
    const FrameNaming naming = namingOf(record);
    std::vector<int> notSelected, beyondPath, missing;
    std::size_t next = 0;  // the first selected frame not yet seen among the files
    for (const FrameFile& f : files) {
        const long long frame = naming.frameOf(f.number);
        if (frame < 0 || frame >= record.frameCount) {
            beyondPath.push_back(f.number);
            continue;
        }
        while (next < selected.size() && selected[next] < frame)
            missing.push_back(selected[next++]);
        if (next < selected.size() && selected[next] == frame) {
            choice.frames.push_back({static_cast<int>(frame), f.file});
            ++next;
        } else {
            notSelected.push_back(f.number);
        }
    }
    while (next < selected.size())
        missing.push_back(selected[next++]);
    choice.missing = frameRanges(missing);
    choice.notSelected = frameRanges(notSelected);
    choice.beyondPath = frameRanges(beyondPath);
    choice.step = selectionStep(selected);
    choice.labelFps = record.fps;
    choice.fps = options.fps.value_or(record.fps / choice.step);
    choice.startTime = options.startTime.value_or(record.startTime);
    choice.frameCount = record.frameCount;
    choice.selection = record.selection;
    return choice;
}

/// Without a record (an older flypath's folder, or frames from elsewhere):
/// every frame file, gaps reported.
FrameChoice chooseAll(std::vector<FrameFile> files, const AssembleOptions& options) {
    FrameChoice choice;
    choice.missing = missingFrames(files);
    choice.frames = std::move(files);
    choice.fps = options.fps.value_or(24.0);
    choice.labelFps = choice.fps;
    choice.startTime = options.startTime.value_or(0.0);
    return choice;
}

void warnAboutChoice(const FrameChoice& choice, const fs::path& framesDir, std::ostream& err) {
    if (!choice.beyondPath.empty()) {
        note(err) << "left out " << frameCount(countFrames(choice.beyondPath), "frame file")
                  << " of " << framesDir.string() << " that the path no longer has ("
                  << describeFrameRanges(choice.beyondPath, 10) << "; it has "
                  << frameCount(choice.frameCount) << ")\n";
    }
    if (!choice.notSelected.empty()) {
        note(err) << "left out " << frameCount(countFrames(choice.notSelected), "frame file")
                  << " of " << framesDir.string() << " that no render selected ("
                  << describeFrameRanges(choice.notSelected, 10) << "; the selection is "
                  << choice.selection << ")\n";
    }
    if (!choice.missing.empty()) {
        const long long missing = countFrames(choice.missing);
        warn(err) << "frames missing from " << framesDir.string() << ": "
                  << describeFrameRanges(choice.missing, 10) << " (" << frameCount(missing)
                  << " in " << choice.missing.size()
                  << (choice.missing.size() == 1 ? " gap" : " gaps")
                  << (choice.selection.empty() ? "" : " of the selection " + choice.selection)
                  << "); assembling the " << choice.frames.size() << " that are there\n";
    }
}

std::string outputList(const SequenceOutputs& outputs) {
    std::string list;
    for (const auto& file : {outputs.gif, outputs.mp4, outputs.sheet}) {
        if (file)
            list += (list.empty() ? "" : ", ") + file->filename().string();
    }
    return list;
}

ProgressStyle progressStyle(const AssembleOptions& options) {
    return options.progress.value_or(::isatty(STDERR_FILENO) ? ProgressStyle::Bar
                                                             : ProgressStyle::Lines);
}

/// The frames to assemble: those of the manifest's record, or every frame
/// file when there is no record or it does not read (said on `err`). Throws
/// Error(BadInput) when that leaves none.
FrameChoice chooseFrames(const std::vector<FrameFile>& files, const fs::path& framesDir,
                         const AssembleOptions& options, std::ostream& err) {
    std::optional<RenderRecord> record;
    try {
        record = RenderManifest::load(manifestFile(options.outDir)).record();
    } catch (const Error& e) {
        warn(err) << e.what() << "; assembling every frame file\n";
    }
    FrameChoice choice;
    if (record) {
        try {
            choice = chooseRecorded(files, *record, options);
        } catch (const Error& e) {
            warn(err) << manifestFile(options.outDir).string() << ": the render's selection '"
                      << record->selection << "' does not read: " << e.what()
                      << "; assembling every frame file\n";
            record.reset();
        }
    }
    if (!record)
        choice = chooseAll(files, options);
    if (choice.frames.empty()) {
        throw Error(ExitCode::BadInput, "no frames to assemble in " + framesDir.string() +
                                            (files.empty() ? " (expected frame_NNNN.png files)"
                                                           : " of the render's selection"));
    }
    return choice;
}

/// The result before any frame is read: the files (written or not), the
/// rate, and the frames left out or missing.
AssembleResult plannedResult(const FrameChoice& choice, const AssembleOptions& options) {
    AssembleResult result;
    result.missingFrames = choice.missing;
    result.leftOut = choice.beyondPath;
    result.leftOut.insert(result.leftOut.end(), choice.notSelected.begin(),
                          choice.notSelected.end());
    result.fps = choice.fps;
    result.gif = options.gif.value_or(options.outDir / AssembleFiles::gif);
    result.mp4 = options.mp4.value_or(options.outDir / AssembleFiles::mp4);
    result.sheet = options.sheet.value_or(options.outDir / AssembleFiles::sheet);
    return result;
}

/// Creates the folders of the outputs that are written.
void createOutputFolders(const SequenceOutputs& outputs) {
    for (const auto& file : {outputs.gif, outputs.mp4, outputs.sheet}) {
        if (file && !file->parent_path().empty()) {
            std::error_code ec;
            fs::create_directories(file->parent_path(), ec);
            if (ec) {
                throw Error(ExitCode::IoError,
                            "cannot create " + file->parent_path().string() + ": " + ec.message());
            }
        }
    }
}

/// Reads the chosen frames, in order, one at a time, into `outputs` and
/// finishes them. Throws Error(Interrupted) when outputs.interrupted() says
/// so, between frames or while an output is finished.
SequenceResult assembleFrames(const FrameChoice& choice, const SequenceOutputs& outputs,
                              AssembleProgress& progress, std::ostream& err) {
    const auto stopped = [&progress] {
        progress.endLine();
        return Error(ExitCode::Interrupted,
                     "interrupted: assembly stopped, its temporaries removed; the outputs of "
                     "earlier runs are kept");
    };
    try {
        SequenceAssembler assembler(outputs, static_cast<int>(choice.frames.size()), err);
        progress.begin(static_cast<int>(choice.frames.size()), outputList(outputs));
        int done = 0;
        for (const FrameFile& f : choice.frames) {
            if (outputs.interrupted())
                throw stopped();
            assembler.add(readRgbImage(f.file), f.number, f.file);
            progress.frameAdded(++done);
        }
        if (outputs.interrupted())
            throw stopped();
        return assembler.finish();
    } catch (const Error& e) {
        if (e.code() == ExitCode::Interrupted || outputs.interrupted())
            throw stopped();
        throw;
    }
}

}  // namespace

AssembleResult assembleOutputs(const AssembleOptions& options, std::ostream& out,
                               std::ostream& err) {
    // Caught from here on: a Ctrl-C stops the assembly between frames or while
    // ffmpeg runs, and the writers remove their temporaries as they unwind.
    InterruptSignals signals;
    const fs::path framesDir = OutputLayout(options.outDir).framesDir();
    const FrameChoice choice = chooseFrames(scanFrames(framesDir), framesDir, options, err);
    warnAboutChoice(choice, framesDir, err);
    AssembleResult result = plannedResult(choice, options);

    AssembleProgress progress(progressStyle(options), err);
    SequenceOutputs outputs;
    outputs.fps = choice.fps;
    outputs.labelFps = choice.labelFps;
    outputs.startTime = choice.startTime;
    outputs.sheetOptions = options.sheetOptions;
    outputs.crf = options.crf;
    outputs.onStep = [&progress](const std::string& what) { progress.step(what); };
    bool interrupted = false;
    outputs.interrupted = [&signals, &interrupted] {
        interrupted = interrupted || signals.take() != 0;
        return interrupted;
    };
    if (!options.noGif)
        outputs.gif = result.gif;
    if (!options.noMp4)
        outputs.mp4 = result.mp4;
    if (!options.noSheet)
        outputs.sheet = result.sheet;
    createOutputFolders(outputs);

    result.sequence = assembleFrames(choice, outputs, progress, err);
    progress.endLine();
    if (!result.sequence.mp4Error.empty()) {
        result.code = ExitCode::IoError;
    } else if (result.sequence.ffmpegMissing && options.mp4) {
        result.code = ExitCode::ToolMissing;
    }
    printAssembleResult(result, out, err);
    return result;
}

void printAssembleResult(const AssembleResult& result, std::ostream& out, std::ostream& err) {
    const SequenceResult& s = result.sequence;
    const double fps = result.fps;
    if (s.gif) {
        const GifInfo& gif = *s.gif;
        const std::string frames = " (" + std::to_string(gif.frameCount) + " frames, ";
        std::string line;
        if (gif.writtenByFfmpeg && gif.minDelayCentiseconds != gif.maxDelayCentiseconds) {
            const double average =
                100.0 * gif.frameCount / static_cast<double>(gif.totalDelayCentiseconds);
            line = frames + std::to_string(gif.minDelayCentiseconds) + " or " +
                   std::to_string(gif.maxDelayCentiseconds) + "/100 s each, " +
                   shortNumber(average, 4) + " fps on average; " + shortNumber(fps, 4) +
                   " fps asked)";
        } else {
            const int delay = gif.minDelayCentiseconds;
            const double plays = 100.0 / delay;
            line =
                frames + std::to_string(delay) + "/100 s each = " + shortNumber(plays, 4) + " fps";
            if (std::abs(plays - fps) > 1e-9) {
                line += "; " + shortNumber(fps, 4) +
                        " fps asked, and GIF delays are whole hundredths of a second";
            }
            line += ")";
        }
        out << "wrote " << result.gif.string() << line << '\n';
    }
    if (s.mp4Written)
        out << "wrote " << result.mp4.string() << " (" << s.frames << " frames)\n";
    if (!s.mp4Error.empty())
        sayError(err) << s.mp4Error << '\n';
    if (s.sheetWritten)
        out << "wrote " << result.sheet.string() << '\n';
}

int runAssemble(const AssembleOptions& options, std::ostream& out, std::ostream& err) {
    return static_cast<int>(assembleOutputs(options, out, err).code);
}

}  // namespace flypath
