#include "render/closed_file_watch.h"

#include <sys/inotify.h>
#include <unistd.h>

namespace flypath {

ClosedFileWatch::ClosedFileWatch(const std::filesystem::path& dir)
    : fd_(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    if (fd_.valid() && ::inotify_add_watch(fd_.get(), dir.c_str(), IN_CLOSE_WRITE) < 0)
        fd_.reset();
}

std::vector<std::string> ClosedFileWatch::take() {
    std::vector<std::string> names;
    if (!fd_.valid())
        return names;
    alignas(inotify_event) char buffer[4096];
    ssize_t got;
    while ((got = ::read(fd_.get(), buffer, sizeof buffer)) > 0) {
        for (ssize_t at = 0; at < got;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
            if (event->len > 0)
                names.emplace_back(event->name);
            at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        }
    }
    return names;
}

}  // namespace flypath
