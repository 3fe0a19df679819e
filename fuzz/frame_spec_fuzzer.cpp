// libFuzzer target: `--frames` and `--size` texts. The first two bytes choose
// the path's frame count; the rest is the text. A rejected text must be an
// Error(BadInput) with a message, nothing else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "render/frame_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2)
        return 0;
    // At most 65535 frames: parseFrameSpec returns every selected frame, so a
    // larger count only makes each run slower without reaching new code.
    const int frameCount = data[0] | (data[1] << 8);
    const std::string_view text(reinterpret_cast<const char*>(data + 2), size - 2);
    try {
        const std::vector<int> frames = flypath::parseFrameSpec(text, frameCount);
        for (std::size_t i = 0; i < frames.size(); ++i) {
            if (frames[i] < 0 || frames[i] >= frameCount || (i > 0 && frames[i] <= frames[i - 1]))
                __builtin_trap();  // the header's promise: sorted, unique, in range
        }
    } catch (const flypath::Error& e) {
        if (e.code() != flypath::ExitCode::BadInput || std::string_view(e.what()).empty())
            __builtin_trap();
    }
    try {
        int width = 0;
        int height = 0;
        flypath::parseImageSize(text, width, height);
        if (width < 1 || height < 1)
            __builtin_trap();
    } catch (const flypath::Error& e) {
        if (e.code() != flypath::ExitCode::BadInput)
            __builtin_trap();
    }
    return 0;
}
