#include "pov/clearance_probe.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "core/input_file.h"
#include "core/number_format.h"
#include "pov/scene_writer.h"

namespace flypath {

namespace {

std::string vector(const Vec3& v) {
    return "<" + exactNumber(v.x, "a probe scene") + ", " + exactNumber(v.y, "a probe scene") +
           ", " + exactNumber(v.z, "a probe scene") + ">";
}

std::string arrayOf(const std::string& name, const std::vector<Vec3>& values) {
    std::string text = "#declare " + name + " = array[" + std::to_string(values.size()) + "] {\n";
    for (std::size_t i = 0; i < values.size(); ++i)
        text += "  " + vector(values[i]) + (i + 1 < values.size() ? ",\n" : "\n");
    return text + "};\n";
}

/// The macro that probes one point: the nearest hit of the fan, then the pattern search
/// of path/clearance_fan.h over directions around it (its constants declared before the
/// macro), which finds the nearest point of any convex surface near that ray: the foot of
/// the perpendicular on a wall, the point towards the centre of a ball.
constexpr const char* kProbeMacro = R"(#macro flypath_probe(Index, P)
  #local Found = false;
  #local Best = 0;
  #local Dir = <0, 0, 1>;
  #for (I, 0, dimension_size(flypath_probe_directions, 1) - 1)
    #local N = <0, 0, 0>;
    #local H = trace(flypath_geometry, P, flypath_probe_directions[I], N);
    #if (vlength(N) > 0)
      #if (!Found | vlength(H - P) < Best)
        #local Found = true;
        #local Best = vlength(H - P);
        #local Dir = flypath_probe_directions[I];
      #end
    #end
  #end
  #if (Found)
    #local Step = radians(flypath_refine_first_step);
    #local Rounds = 0;
    #while (Step > flypath_refine_least_step & Rounds < flypath_refine_rounds)
      #local Rounds = Rounds + 1;
      #if (abs(Dir.y) < flypath_refine_up_limit)
        #local U = vnormalize(vcross(Dir, y));
      #else
        #local U = vnormalize(vcross(Dir, x));
      #end
      #local Around = array[4] {U, -U, vcross(Dir, U), -vcross(Dir, U)};
      #local Closer = false;
      #for (K, 0, 3)
        #local Try = vnormalize(Dir + tan(Step) * Around[K]);
        #local N = <0, 0, 0>;
        #local H = trace(flypath_geometry, P, Try, N);
        #if (vlength(N) > 0)
          #if (vlength(H - P) < Best)
            #local Best = vlength(H - P);
            #local Dir = Try;
            #local Closer = true;
          #end
        #end
      #end
      #if (!Closer)
        #local Step = Step / 2;
      #end
    #end
    #local Text = str(Best, 0, 12);
  #else
    #local Text = "inf";
  #end
  #debug concat("flypath_clearance ", str(Index, 0, 0), " ", Text, " ",
                str(inside(flypath_geometry, P), 0, 0), "\n")
#end
)";

}  // namespace

std::string clearanceProbeText(const std::vector<ClearancePoint>& points,
                               const std::string& sceneInclude, ProbeTiming timing, double t0,
                               double fps) {
    const ClearancePoint& first = points.front();
    std::string text = "// Written by flypath check --clearance: the distance from points " +
                       std::to_string(first.index) + "-" + std::to_string(points.back().index) +
                       " to the scene's flypath_geometry (docs/clearance.md).\n#version 3.7;\n";
    if (timing == ProbeTiming::Static) {
        text += "#declare flypath_frame = " + exactNumber(first.frame, "a probe scene") + ";\n";
        text += "#declare flypath_time = " + exactNumber(first.time, "a probe scene") + ";\n";
    } else {
        text += "#declare flypath_time = clock;\n";
        text += "#declare flypath_frame = (clock - " + exactNumber(t0, "a probe scene") + ") * " +
                exactNumber(fps, "a probe scene") + ";\n";
    }
    text += "#include " + sdlIncludeName(sceneInclude) + "\n";
    text += "#ifndef (flypath_geometry)\n#error \"" + std::string(kNoGeometryMarker) +
            " declared by the scene\"\n#end\n";
    text += arrayOf("flypath_probe_directions", probeDirections(kProbeDirections));
    std::vector<Vec3> positions;
    for (const ClearancePoint& p : points)
        positions.push_back(p.position);
    text += arrayOf("flypath_probe_points", positions);
    text += "#declare flypath_refine_first_step = " +
            exactNumber(kRefineFirstStepDegrees, "a probe scene") + ";\n";
    text += "#declare flypath_refine_least_step = " +
            exactNumber(kRefineLeastStepRadians, "a probe scene") + ";\n";
    text += "#declare flypath_refine_rounds = " + std::to_string(kRefineMaxRounds) + ";\n";
    text += "#declare flypath_refine_up_limit = " + exactNumber(kRefineUpLimit, "a probe scene") +
            ";\n";
    text += kProbeMacro;
    const std::string firstIndex = std::to_string(first.index);
    if (timing == ProbeTiming::Static) {
        text += "#for (I, 0, " + std::to_string(points.size() - 1) + ")\n  flypath_probe(" +
                firstIndex + " + I, flypath_probe_points[I])\n#end\n";
    } else {  // frame_number runs over the indices of the points (+KFI/+KFF)
        text += "flypath_probe(frame_number, flypath_probe_points[frame_number - " + firstIndex +
                "])\n";
    }
    return text;
}

std::vector<ProbeResult> parseProbeResults(const std::string& log) {
    std::vector<ProbeResult> results;
    std::istringstream lines(log);
    std::string line;
    const std::string prefix = kProbeLinePrefix;
    while (std::getline(lines, line)) {
        const std::size_t at = line.find(prefix);
        if (at == std::string::npos)
            continue;
        std::istringstream fields(line.substr(at + prefix.size()));
        std::string index, distance, inside;
        if (!(fields >> index >> distance >> inside))
            continue;
        ProbeResult r;
        const auto [end, error] =
            std::from_chars(index.data(), index.data() + index.size(), r.index);
        if (error != std::errc() || end != index.data() + index.size())
            continue;
        if (distance == "inf") {
            r.distance = std::numeric_limits<double>::infinity();
        } else {
            const auto parsed =
                std::from_chars(distance.data(), distance.data() + distance.size(), r.distance);
            if (parsed.ec != std::errc() || !std::isfinite(r.distance) || r.distance < 0.0)
                continue;
        }
        r.inside = inside == "1";
        results.push_back(r);
    }
    return results;
}

namespace {

bool identifierChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

/// sceneUsesTime for one file's text.
bool textUsesTime(const std::string& text) {
    std::string previousDirective;  // the last `#word`, for `#ifdef (flypath_frame)`
    for (std::size_t i = 0; i < text.size();) {
        if (text.compare(i, 2, "//") == 0) {
            i = text.find('\n', i);
            if (i == std::string::npos)
                break;
        } else if (text.compare(i, 2, "/*") == 0) {
            i = text.find("*/", i + 2);
            if (i == std::string::npos)
                break;
            i += 2;
        } else if (text[i] == '"') {
            i = text.find('"', i + 1);
            if (i == std::string::npos)
                break;
            ++i;
        } else if (identifierChar(text[i]) && (i == 0 || !identifierChar(text[i - 1]))) {
            std::size_t end = i;
            while (end < text.size() && identifierChar(text[end]))
                ++end;
            const std::string word = text.substr(i, end - i);
            const bool directive = i > 0 && text[i - 1] == '#';
            if (!directive) {
                if (word == "clock" || word == "clock_delta" || word == "frame_number" ||
                    word == "flypath_time")
                    return true;
                if (word == "flypath_frame" && previousDirective != "ifdef" &&
                    previousDirective != "ifndef")
                    return true;
            }
            previousDirective = directive ? word : "";
            i = end;
        } else {
            ++i;
        }
    }
    return false;
}

}  // namespace

bool sceneUsesTime(const std::vector<std::filesystem::path>& files) {
    for (const std::filesystem::path& file : files) {
        FileProblem problem;
        const std::optional<std::string> text =
            readRegularFile(file, kDefaultMaxFileBytes, problem);
        if (!text)
            return true;  // unread: assume it animates rather than probe at the wrong time
        if (textUsesTime(*text))
            return true;
    }
    return false;
}

}  // namespace flypath
