#include "commands/sample_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "core/exact_number.h"
#include "path/path_file.h"
#include "path/sampling.h"

namespace flypath {
namespace {

std::string number(double v) {
    if (v == 0.0)
        v = 0.0;  // no "-0"
    return exactNumber(v, "sample's output");
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char escaped[8];
                    std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
                    out += escaped;
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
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
    out_ << "{\n  \"path\": " << jsonString(path.file.string())
         << ",\n  \"orientation\": " << jsonString(std::string(toString(path.orientation)))
         << ",\n  \"fps\": " << number(path.fps) << ",\n  \"frames\": [";
}

void SampleWriter::row(const Pose& p) {
    const Quat& q = p.orientation;
    if (format_ == SampleFormat::Csv) {
        out_ << p.frame << ',' << number(p.time) << ',' << number(p.position.x) << ','
             << number(p.position.y) << ',' << number(p.position.z) << ',' << number(q.w) << ','
             << number(q.x) << ',' << number(q.y) << ',' << number(q.z) << ',' << number(p.fov)
             << '\n';
        return;
    }
    out_ << (rows_ == 0 ? "\n" : ",\n") << "    {\"frame\": " << p.frame
         << ", \"time\": " << number(p.time) << ", \"position\": [" << number(p.position.x) << ", "
         << number(p.position.y) << ", " << number(p.position.z) << "], \"quaternion\": ["
         << number(q.w) << ", " << number(q.x) << ", " << number(q.y) << ", " << number(q.z)
         << "], \"fov\": " << number(p.fov) << "}";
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
        err << "flypath: error: --fps must be a positive number\n";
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
            err << "flypath: error: " << e.what() << '\n';
            return static_cast<int>(e.code());
        }
    }
    // The path is valid: rows are written as they are sampled, one pose in
    // memory at a time (a 100,000-key path has millions of frames).
    printDiagnostics(err, warnings);
    SampleWriter writer(out, options.format, path);
    forEachSample(path, path.orientation, [&](const Pose& pose) { writer.row(pose); });
    writer.end();
    out.flush();
    return static_cast<int>(ExitCode::Ok);
}

}  // namespace flypath
