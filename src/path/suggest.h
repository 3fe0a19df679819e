#pragma once
/// Spelling help for messages: "did you mean 'position'?".

#include <string>
#include <string_view>
#include <vector>

namespace flypath {

/// Optimal-string-alignment edit distance (insert, delete, substitute, swap
/// two neighbours), case-sensitive.
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` when it is close enough to be a likely typo
/// (a case-only difference, or at most 1 edit for words of up to 4 letters,
/// 2 up to 8, 3 beyond); empty otherwise.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// "a, b, c" (each quoted with ' when `quote`).
std::string joinNames(const std::vector<std::string>& names, bool quote = false);

}  // namespace flypath
