#include "core/messages.h"

#include <ostream>

namespace flypath {

std::string_view messagePrefix(MessageKind kind) {
    switch (kind) {
        case MessageKind::Note:
            return "flypath: note: ";
        case MessageKind::Warning:
            return "flypath: warning: ";
        case MessageKind::Error:
            return "flypath: error: ";
        case MessageKind::Plain:
            break;
    }
    return "flypath: ";
}

std::ostream& say(std::ostream& err) {
    return err << messagePrefix(MessageKind::Plain);
}

std::ostream& note(std::ostream& err) {
    return err << messagePrefix(MessageKind::Note);
}

std::ostream& warn(std::ostream& err) {
    return err << messagePrefix(MessageKind::Warning);
}

std::ostream& sayError(std::ostream& err) {
    return err << messagePrefix(MessageKind::Error);
}

std::string messageLine(MessageKind kind, std::string_view text) {
    std::string line(messagePrefix(kind));
    line += text;
    return line;
}

}  // namespace flypath
