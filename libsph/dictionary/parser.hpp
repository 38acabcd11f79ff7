// Recursive-descent parser of dictionary text (entries, sub-dictionaries, values, lists),
// shared by parseDictionary and Dictionary::set. Internal to the dictionary module.
#pragma once
#include "dictionary/dictionary.hpp"
#include "dictionary/tokenizer.hpp"

#include <string>
#include <vector>

namespace sph {

class Parser {
  public:
    // `file` names the text in messages; `isFile` false for a command-line value (no lines).
    Parser(const std::string& text, std::string file, bool isFile);

    // Reads entries into `dict`: to the end of the text, or when `braced` up to the '}'
    // closing the '{' already read at line `openLine`.
    void parseEntries(Dictionary& dict, bool braced, int openLine);

    // A whole command-line value: tokens with an optional final ';', or "{ ... }".
    // `name` is the key in messages; sub-dictionaries get the dotted `path`.
    [[nodiscard]] Entry parseOverride(const std::string& name, const std::string& path);

  private:
    [[nodiscard]] const LexToken& peek() const { return tokens_[pos_]; }
    const LexToken& next() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }
    [[noreturn]] void fail(int line, const std::string& message) const;
    [[noreturn]] void missingSemicolon(const std::string& key, int valueLine, const LexToken& found) const;

    // Tokens after `key` up to ';' (or, when !requireSemicolon, the end of the text).
    std::vector<Token> parseValue(const std::string& key, int keyLine, bool requireSemicolon);
    // One word, number, string or parenthesised list; `endLine` gets its last line.
    Token parseItem(int& endLine);
    void enter(int line); // guards against runaway nesting

    std::vector<LexToken> tokens_;
    std::size_t pos_ = 0;
    std::string file_;
    int depth_ = 0;
};

} // namespace sph
