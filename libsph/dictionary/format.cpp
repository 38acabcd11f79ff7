// Pieces of dictionary error messages: token descriptions and rendering.
#include "dictionary/format.hpp"

namespace sph {

std::string Token::describe() const
{
    switch (type) {
    case Type::word:
        return "word '" + shortened(text) + "'";
    case Type::number:
        return "number " + shortened(text);
    case Type::string:
        return "string \"" + shortened(text) + "\"";
    case Type::list:
        return items.empty() ? "empty list" : "list of " + std::to_string(items.size());
    }
    return "value";
}

std::string renderToken(const Token& token)
{
    switch (token.type) {
    case Token::Type::string: {
        std::string out = "\"";
        for (const char c : token.text) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        return out + "\"";
    }
    case Token::Type::list: {
        std::string out = "(";
        for (std::size_t i = 0; i < token.items.size(); ++i)
            out += (i ? " " : "") + renderToken(token.items[i]);
        return out + ")";
    }
    default:
        return token.text;
    }
}

std::string describeValue(const std::vector<Token>& tokens)
{
    if (tokens.empty()) return "no value";
    if (tokens.size() == 1) return tokens.front().describe();
    std::string out = std::to_string(tokens.size()) + " values (";
    for (std::size_t i = 0; i < tokens.size(); ++i)
        out += (i ? " " : "") + shortened(renderToken(tokens[i]));
    return out + ")";
}

std::string fileLine(const std::string& file, int line)
{
    return line > 0 ? file + " line " + std::to_string(line) : file;
}

std::string openedAt(int line)
{
    return line > 0 ? " opened at line " + std::to_string(line) : "";
}

std::string shortened(const std::string& text)
{
    constexpr std::size_t longest = 80;
    if (text.size() <= longest) return text;
    return text.substr(0, longest) + "... (" + std::to_string(text.size()) + " characters)";
}

std::string parenthesised(const std::vector<std::string>& words)
{
    std::string out = "(";
    for (std::size_t i = 0; i < words.size(); ++i)
        out += (i ? " " : "") + words[i];
    return out + ")";
}

} // namespace sph
