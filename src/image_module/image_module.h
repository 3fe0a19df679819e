#pragma once
/// The OpenImageIO half of flypath, as the rest of flypath sees it.
///
/// Everything that reads or writes images (src/image, src/report and
/// src/image_commands: the `assemble` and `compare` commands, their report
/// pages and this module's entry point) is built into libflypath_images.so,
/// the only part of flypath linked with OpenImageIO. The `flypath`
/// executable does not link it: it loads it with dlopen the first time an
/// image is needed. OpenImageIO brings about 260 shared libraries, bound at
/// load time (BIND_NOW), and loading them takes about 0.35 s of CPU on the
/// machines in the README. So `sample`, `check` and `emit` start in
/// milliseconds, and `render` loads the library on a thread once its cores
/// fall idle (RenderOptions::whenCoresFallIdle), for its report page.
///
/// This folder is flypath_core's side of the module: the table, and the
/// loader (image_module_loader.cpp); image_commands/image_module_entry.cpp
/// fills the table in. It is of the commands' rank, the highest stage it
/// serves, and names no OpenImageIO type: the option and result structs it
/// passes carry plain values (image/sequence_types.h), so flypath_core
/// includes it without OpenImageIO's headers.
///
/// Tests link libflypath_images.so directly; imageModule() then finds it
/// already loaded.

#include <filesystem>
#include <ostream>
#include <vector>

#include "image_commands/assemble_command.h"
#include "image_commands/compare_command.h"
#include "path/clearance.h"
#include "render/frame_check.h"
#include "render/output_layout.h"

namespace flypath {

/// The entry points of libflypath_images.so. Only flypath's own build of
/// the library is ever loaded (next to the executable, see
/// imageModuleFile()), so C++ types cross the boundary as they are.
struct ImageModule {
    /// Version of this struct; a library of another layout is refused.
    int version = 0;
    /// frame_sequence.h: a complete `width` x `height` image on disk.
    bool (*imageReadsBack)(const std::filesystem::path& file, int width, int height) = nullptr;
    /// assemble_command.h
    AssembleResult (*assembleOutputs)(const AssembleOptions& options, std::ostream& out,
                                      std::ostream& err) = nullptr;
    int (*runAssemble)(const AssembleOptions& options, std::ostream& out,
                       std::ostream& err) = nullptr;
    /// compare_command.h
    int (*runCompare)(const CompareOptions& options, const ModeRenderer& render, std::ostream& out,
                      std::ostream& err) = nullptr;
    /// report/path_map.h: the top-down map (`flypath check --plot`), with the clearance
    /// curve below it when `clearance` is not null
    void (*writePathMap)(const CameraPath& path, const std::vector<OrientationMode>& modes,
                         const std::filesystem::path& file,
                         const ClearanceCurve* clearance) = nullptr;
    /// report_pages.h: `flypath render`'s report page
    std::filesystem::path (*writeRenderPage)(const CameraPath& path, OrientationMode mode,
                                             const OutputLayout& layout,
                                             const ClearanceCurve* clearance) = nullptr;
};

inline constexpr int kImageModuleVersion = 4;

/// The name of the library's one exported C function, which returns its
/// ImageModule.
inline constexpr const char* kImageModuleSymbol = "flypath_image_module";

/// Where the library is looked for: $FLYPATH_IMAGE_MODULE when set, else
/// libflypath_images.so in ../lib/flypath next to the running executable
/// (the build tree and an installed tree have the same layout).
std::filesystem::path imageModuleFile();

/// The loaded library, loading it on first use (once, from any thread).
/// Throws Error(ToolMissing) naming the file when it cannot be loaded.
const ImageModule& imageModule();

}  // namespace flypath

/// Defined by libflypath_images.so (image_commands/image_module_entry.cpp).
extern "C" const flypath::ImageModule* flypath_image_module();
