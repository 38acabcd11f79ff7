// Pieces of dictionary error messages shared by the parser, lookup and set():
// values rendered as written, "file line N", "opened at line N".
#pragma once
#include "dictionary/dictionary.hpp"

#include <string>
#include <vector>

namespace sph {

// The token as it would be written: abc, 3, "a b", (1 (2 3)).
[[nodiscard]] std::string renderToken(const Token& token);
// What a value is, for "found ...": "number 3" for one token, "3 values (1.5 a 2)" for more.
[[nodiscard]] std::string describeValue(const std::vector<Token>& tokens);
// "system/controlDict line 3", or the file alone when the line is 0.
[[nodiscard]] std::string fileLine(const std::string& file, int line);
// " opened at line 3", or "" when the line is 0 (command-line values).
[[nodiscard]] std::string openedAt(int line);
// The text itself when short; else its first 80 characters, "..." and its length, so that an
// error line never echoes a huge token whole: "aaaa...aaa... (52428800 characters)".
[[nodiscard]] std::string shortened(const std::string& text);
// "(a b c)".
[[nodiscard]] std::string parenthesised(const std::vector<std::string>& words);

} // namespace sph
