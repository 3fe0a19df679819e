// The entry point of libflypath_images.so. See image_module.h.
#include "image/frame_sequence.h"
#include "image_commands/assemble_command.h"
#include "image_commands/compare_command.h"
#include "image_commands/report_pages.h"
#include "image_module/image_module.h"
#include "report/path_map.h"

extern "C" const flypath::ImageModule* flypath_image_module() {
    static const flypath::ImageModule module = {
        flypath::kImageModuleVersion, &flypath::imageReadsBack, &flypath::assembleOutputs,
        &flypath::runAssemble,        &flypath::runCompare,     &flypath::writePathMap,
        &flypath::writeRenderPage,
    };
    return &module;
}
