#pragma once
/// Moved: core/number_format.h writes every number (this header forwards to it
/// until the last includes of it are gone).
#include "core/number_format.h"
