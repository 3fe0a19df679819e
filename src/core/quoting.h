#pragma once
/// Names as data in the text flypath writes for other languages: one quoting function per
/// language, so that a file or folder name (whatever its bytes) lands in a script as the
/// value it is, never as code (docs/rendering.md, "Reliability").

#include <string>

namespace flypath {

/// `word` as one sh word that means exactly `word`: as is when it holds only
/// characters sh never interprets (letters, digits, `+-_./=:,`), else in single
/// quotes, a quote itself written `'\''`. Spaces, `$(`, backquotes, newlines
/// and `'` in folder names are safe.
std::string shellQuote(const std::string& word);

}  // namespace flypath
