#pragma once
/// Words for the shell scripts flypath writes (emit's render.sh, farm's
/// sbatch and submit scripts).

#include <string>

namespace flypath {

/// `word` as one sh word that means exactly `word`: as is when it holds only
/// characters sh never interprets (letters, digits, `+-_./=:,`), else in single
/// quotes, a quote itself written `'\''`. Spaces, `$(`, backquotes, newlines
/// and `'` in folder names are safe.
std::string shellQuote(const std::string& word);

}  // namespace flypath
