// Part of flypath_core (no OpenImageIO here): finds and loads
// libflypath_images.so. See image_module.h.
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>

#include "core/error.h"
#include "image_module/image_module.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

const ImageModule* load() {
    const fs::path file = imageModuleFile();
    const std::string hint =
        " (flypath's image library; rebuild with `cmake --build --preset "
        "release`, or point FLYPATH_IMAGE_MODULE at it)";
    void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = ::dlerror();
        throw Error(ExitCode::ToolMissing,
                    "cannot load '" + file.string() + "': " + (why ? why : "unknown error") + hint);
    }
    using Entry = const ImageModule* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, kImageModuleSymbol));
    const ImageModule* module = entry ? entry() : nullptr;
    if (!module || module->version != kImageModuleVersion) {
        throw Error(ExitCode::ToolMissing,
                    "'" + file.string() + "' is not this flypath's image library" + hint);
    }
    return module;
}

std::once_flag gLoaded;
const ImageModule* gModule = nullptr;

}  // namespace

fs::path imageModuleFile() {
    if (const char* override = std::getenv("FLYPATH_IMAGE_MODULE"); override && *override)
        return override;
    std::error_code ec;
    const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
    const fs::path bin = ec ? fs::current_path() : executable.parent_path();
    return (bin / FLYPATH_IMAGE_MODULE_DIR / "libflypath_images.so").lexically_normal();
}

const ImageModule& imageModule() {
    // A load that throws leaves the flag unset: a later call tries again.
    std::call_once(gLoaded, [] { gModule = load(); });
    return *gModule;
}

}  // namespace flypath
