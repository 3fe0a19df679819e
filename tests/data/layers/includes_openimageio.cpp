// Compiled by the ctest layers.core_rejects_openimageio with flypath_core's
// include directories: it must fail, because core may not include OpenImageIO.
#include <OpenImageIO/imagebuf.h>
