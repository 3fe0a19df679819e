#pragma once
/// Numbers as flypath writes them into files other programs read: scenes,
/// `sample`'s CSV and JSON.

#include <stdexcept>
#include <string>

namespace flypath {

/// A nan or an infinity about to be written. The path limits (PathLimits)
/// keep every sampled number finite, so this is a bug in flypath, never an
/// input error: a std::logic_error, which main reports as an internal error.
class NonFiniteOutput : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

/// `value` as "%.17g", which reads back as the same double. The last line of
/// defence against a nan in a scene or a CSV: throws NonFiniteOutput naming
/// `destination` ("a POV-Ray scene") when `value` is not finite.
std::string exactNumber(double value, const char* destination);

/// exactNumber's text appended to `text` (no temporary string: `sample` writes
/// ten numbers a frame, millions of frames).
void appendExactNumber(std::string& text, double value, const char* destination);

/// `value` as printf's "%.*f" with `decimals` (0 to 17) appended to `text`, nan
/// and infinity included: for tables people read (`check` writes six numbers a
/// segment, hundreds of thousands of segments).
void appendFixedNumber(std::string& text, double value, int decimals);

}  // namespace flypath
