// Edit distance (optimal string alignment) and the nearest-key choice behind
// "did you mean ...?" suggestions.
#include "dictionary/dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdlib>

namespace sph {

namespace {

std::string lowerCase(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

} // namespace

int editDistance(const std::string& a, const std::string& b)
{
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    // d[i][j]: distance between the first i characters of a and the first j of b.
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
    for (std::size_t i = 0; i <= n; ++i)
        d[i][0] = int(i);
    for (std::size_t j = 0; j <= m; ++j)
        d[0][j] = int(j);
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1); // transposition
        }
    }
    return d[n][m];
}

std::string nearestKey(const std::string& key, const std::vector<std::string>& candidates)
{
    // A difference in case only counts as one edit: `EndTime`, `ENDTIME` -> `endTime`.
    const std::string lowerKey = lowerCase(key);
    int best = INT_MAX;
    std::string nearest;
    const int length = int(key.size());
    const int allowed = std::max(1, length / 3);
    for (const std::string& candidate : candidates) {
        // The distance is at least the difference in length: no table for hopeless candidates
        // (a 50 MB word against `endTime`).
        if (std::abs(length - int(candidate.size())) > allowed) continue;
        const int d =
            std::min(editDistance(key, candidate), editDistance(lowerKey, lowerCase(candidate)) + 1);
        if (d < best) {
            best = d;
            nearest = candidate;
        }
    }
    // Close means at most one edit per three characters (at least one), and never a rewrite
    // of the whole word: `endTme` -> `endTime`, `nu` -> `mu`, but `x` suggests nothing.
    const bool close = best <= allowed && best < length;
    return close ? nearest : "";
}

} // namespace sph
