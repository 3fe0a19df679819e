#include "commands/sample_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>
#include <string>

#include "core/json_text.h"
#include "core/messages.h"
#include "core/number_format.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render/frame_spec.h"

namespace flypath {
namespace {

/// A finite number as JSON: checked as the CSV's numbers are (NonFiniteOutput
/// otherwise), and -0 written as 0.
nlohmann::ordered_json jsonNumber(double v) {
    exactNumber(v, "sample's output");
    return v == 0.0 ? 0.0 : v;
}

}  // namespace

const EnumNames<SampleFormat>& sampleFormatNames() {
    static const EnumNames<SampleFormat> names{{SampleFormat::Csv, "csv"},
                                               {SampleFormat::Json, "json"}};
    return names;
}

SampleWriter::SampleWriter(std::ostream& out, SampleFormat format, const CameraPath& path)
    : out_(out), format_(format) {
    if (format_ == SampleFormat::Csv) {
        out_ << kSampleCsvHeader << '\n';
        return;
    }
    // One frame per line: the document is nlohmann-json's, the line breaks are ours.
    out_ << "{\n  \"path\": " << dumpJson(path.file.string())
         << ",\n  \"orientation\": " << dumpJson(std::string(toString(path.orientation)))
         << ",\n  \"fps\": " << dumpJson(jsonNumber(path.fps)) << ",\n  \"frames\": [";
}

void SampleWriter::row(const Pose& p) {
    const Quat& q = p.orientation;
    if (format_ == SampleFormat::Csv) {
        // The row is built in one reused string and written at once: streaming
        // each field cost a quarter of a long path's `sample`.
        char frame[16];
        line_.assign(frame, std::to_chars(frame, frame + sizeof frame, p.frame).ptr);
        for (const double v :
             {p.time, p.position.x, p.position.y, p.position.z, q.w, q.x, q.y, q.z, p.fov}) {
            line_ += ',';
            appendExactNumber(line_, v, "sample's output", NegativeZero::AsZero);
        }
        line_ += '\n';
        out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
        ++rows_;
        return;
    }
    nlohmann::ordered_json frame;
    frame["frame"] = p.frame;
    frame["time"] = jsonNumber(p.time);
    frame["position"] = {jsonNumber(p.position.x), jsonNumber(p.position.y),
                         jsonNumber(p.position.z)};
    frame["quaternion"] = {jsonNumber(q.w), jsonNumber(q.x), jsonNumber(q.y), jsonNumber(q.z)};
    frame["fov"] = jsonNumber(p.fov);
    out_ << (rows_ == 0 ? "\n    " : ",\n    ") << dumpJson(frame);
    ++rows_;
}

void SampleWriter::end() {
    if (format_ == SampleFormat::Json)
        out_ << "\n  ]\n}\n";
}

void writeSamplesCsv(std::ostream& out, const std::vector<Pose>& poses) {
    SampleWriter writer(out, SampleFormat::Csv, CameraPath());
    for (const Pose& p : poses)
        writer.row(p);
    writer.end();
}

void writeSamplesJson(std::ostream& out, const CameraPath& path, const std::vector<Pose>& poses) {
    SampleWriter writer(out, SampleFormat::Json, path);
    for (const Pose& p : poses)
        writer.row(p);
    writer.end();
}

int runSample(const SampleOptions& options, std::ostream& out, std::ostream& err) {
    if (options.fps && !(std::isfinite(*options.fps) && *options.fps > 0.0)) {
        sayError(err) << "--fps must be a positive number\n";
        return static_cast<int>(ExitCode::BadInput);
    }
    std::vector<Diagnostic> warnings;
    CameraPath path;
    try {
        path = loadPathFileForMode(options.pathFile, options.orientation, &warnings);
    } catch (const InputError& e) {
        printDiagnostics(err, e.diagnostics());
        return static_cast<int>(ExitCode::BadInput);
    }
    if (options.fps) {
        try {
            setFrameRate(path, *options.fps);
        } catch (const Error& e) {
            sayError(err) << e.what() << '\n';
            return static_cast<int>(e.code());
        }
    }
    std::vector<int> selected;
    if (!options.frames.empty()) {
        try {
            std::string cut;
            selected = parseFrameSpec(options.frames, frameCount(path), &cut);
            if (!cut.empty() && options.warnings)
                note(err) << cut << '\n';
        } catch (const Error& e) {
            sayError(err) << e.what() << '\n';
            return static_cast<int>(e.code());
        }
    }
    // The path is valid: rows are written as they are sampled, one pose in
    // memory at a time (a 100,000-key path has millions of frames).
    if (options.warnings)
        printDiagnostics(err, warnings);
    SampleWriter writer(out, options.format, path);
    // A selection is still sampled from frame 0: a row's quaternion sign follows the
    // frames before it, and the rows must be the whole sample's, byte for byte.
    auto next = selected.begin();
    forEachSample(path, path.orientation, [&](const Pose& pose) {
        if (options.frames.empty()) {
            writer.row(pose);
        } else if (next != selected.end() && *next == pose.frame) {
            writer.row(pose);
            ++next;
        }
    });
    writer.end();
    if (options.describe) {
        say(err) << "sampled " << writer.rows() << " frames of " << path.file.string() << " at "
                 << path.fps << " fps, orientation " << toString(path.orientation) << "\n";
    }
    out.flush();
    return static_cast<int>(ExitCode::Ok);
}

}  // namespace flypath
