#include "path/scene_name.h"

#include <cstdio>

namespace flypath {

std::string sceneFileNameProblem(const std::string& name) {
    for (size_t i = 0; i < name.size(); ++i) {
        const auto byte = static_cast<unsigned char>(name[i]);
        if (byte >= 0x80) {
            return "its name is not ASCII, and POV-Ray 3.7 turns every non-ASCII character of a "
                   "file name into a space, so it could not open it; rename the file (its "
                   "folder may be named anything)";
        }
        if (byte < 0x20 || byte == 0x7f) {
            return "its name holds a control character (byte " + std::to_string(byte) +
                   "), which a POV-Ray string cannot hold; rename the file";
        }
        if (name[i] == '\\' && (i + 1 == name.size() || name[i + 1] == '"')) {
            return "a backslash before a quote or at the end of its name cannot be written in "
                   "POV-Ray's #include; rename the file";
        }
    }
    return {};
}

std::string withVisibleControls(const std::string& text) {
    std::string visible;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\x%02x", byte);
            visible += escape;
        } else {
            visible += c;
        }
    }
    return visible;
}

}  // namespace flypath
