#include "path/suggest.h"

#include <algorithm>
#include <cctype>

namespace flypath {

int editDistance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
    for (std::size_t i = 0; i <= n; ++i)
        d[i][0] = static_cast<int>(i);
    for (std::size_t j = 0; j <= m; ++j)
        d[0][j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

static std::string lowerCase(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
    const std::string lowered = lowerCase(word);
    for (const std::string& c : candidates) {
        if (lowerCase(c) == lowered)
            return c;
    }
    const int allowed = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : 3;
    std::string best;
    int bestDistance = allowed + 1;
    for (const std::string& c : candidates) {
        const int d = editDistance(lowered, lowerCase(c));
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

std::string joinNames(const std::vector<std::string>& names, bool quote) {
    std::string out;
    for (const std::string& n : names) {
        if (!out.empty())
            out += ", ";
        out += quote ? "'" + n + "'" : n;
    }
    return out;
}

}  // namespace flypath
