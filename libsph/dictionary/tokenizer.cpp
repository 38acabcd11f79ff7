// Tokenizer of dictionary text: a single pass over the characters, tracking lines, that
// reports unterminated comments and strings where they were opened.
#include "dictionary/tokenizer.hpp"

#include "core/error.hpp"
#include "dictionary/format.hpp"

#include <cctype>
#include <charconv>
#include <string_view>

namespace sph {

namespace {

std::string_view withoutPlus(std::string_view s)
{
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    return s;
}

class Lexer {
  public:
    Lexer(const std::string& text, const std::string& file, bool withLines)
        : text_(text), file_(file), withLines_(withLines)
    {
    }

    std::vector<LexToken> run()
    {
        std::vector<LexToken> tokens;
        // A UTF-8 byte-order mark, which some editors write at the start of a file, is skipped.
        if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = lineStart_ = 3;
        while (true) {
            skipSpaceAndComments();
            if (pos_ >= text_.size()) break;
            tokens.push_back(readToken());
        }
        tokens.push_back({LexToken::Kind::end, withLines_ ? "end of file" : "end of the value", lastLine()});
        return tokens;
    }

  private:
    [[nodiscard]] int line() const { return withLines_ ? line_ : 0; }
    // The last line of the text (a final newline does not start a new line).
    [[nodiscard]] int lastLine() const
    {
        if (!withLines_) return 0;
        const bool finalNewline = !text_.empty() && text_.back() == '\n';
        return finalNewline && line_ > 1 ? line_ - 1 : line_;
    }
    [[nodiscard]] bool at(char a, char b) const
    {
        return pos_ + 1 < text_.size() && text_[pos_] == a && text_[pos_ + 1] == b;
    }
    [[noreturn]] void fail(int line, const std::string& message) const
    {
        throw Error(located(file_, line, message));
    }

    void skipSpaceAndComments()
    {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') {
                ++line_;
                lineStart_ = ++pos_;
            } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
                ++pos_;
            } else if (at('/', '/')) {
                while (pos_ < text_.size() && text_[pos_] != '\n')
                    ++pos_;
            } else if (at('/', '*')) {
                skipBlockComment();
            } else {
                return;
            }
        }
    }

    void skipBlockComment()
    {
        const int open = line();
        pos_ += 2;
        while (!at('*', '/')) {
            if (pos_ >= text_.size())
                fail(lastLine(), "unexpected " +
                                     std::string(withLines_ ? "end of file" : "end of the value") +
                                     ": comment '/*'" + openedAt(open) + " is not closed (missing '*/')");
            if (text_[pos_] == '\n') {
                ++line_;
                lineStart_ = pos_ + 1;
            }
            ++pos_;
        }
        pos_ += 2;
    }

    LexToken readToken()
    {
        const char c = text_[pos_];
        const auto punctuation = [&](LexToken::Kind kind) {
            ++pos_;
            return LexToken{kind, std::string(1, c), line()};
        };
        switch (c) {
        case '(':
            return punctuation(LexToken::Kind::openParen);
        case ')':
            return punctuation(LexToken::Kind::closeParen);
        case '{':
            return punctuation(LexToken::Kind::openBrace);
        case '}':
            return punctuation(LexToken::Kind::closeBrace);
        case ';':
            return punctuation(LexToken::Kind::semicolon);
        case '"':
            return readString();
        default:
            break;
        }
        if (!isWordChar(c))
            fail(line(), "unexpected character (code " + std::to_string(static_cast<unsigned char>(c)) + ")");
        if (at('*', '/')) fail(line(), "found '*/' without an opening '/*'");
        return readWord();
    }

    LexToken readString()
    {
        LexToken token{LexToken::Kind::string, "", line()};
        ++pos_;
        while (true) {
            if (pos_ >= text_.size() || text_[pos_] == '\n')
                fail(line(), "unterminated string: '\"'" + openedAt(token.line) +
                                 " is not closed before the end of the line");
            const char c = text_[pos_];
            if (c == '"') break;
            if (c == '\\' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\')) {
                token.text += text_[pos_ + 1];
                pos_ += 2;
            } else {
                token.text += c;
                ++pos_;
            }
        }
        ++pos_;
        return token;
    }

    // A non-breaking space (U+00A0, UTF-8 C2 A0) looks like a space but would be part of a word.
    void refuseNonBreakingSpace() const
    {
        if (!at('\xC2', '\xA0')) return;
        std::string where = "non-breaking space (U+00A0)";
        if (withLines_) where += " at column " + std::to_string(pos_ - lineStart_ + 1);
        fail(line(), where + "; replace it by an ordinary space");
    }

    LexToken readWord()
    {
        LexToken token{LexToken::Kind::word, "", line()};
        const std::size_t start = pos_;
        while (pos_ < text_.size() && isWordChar(text_[pos_]) && !at('/', '/') && !at('/', '*')) {
            refuseNonBreakingSpace();
            ++pos_;
        }
        token.text.assign(text_, start, pos_ - start);
        if (isNumber(token.text)) token.kind = LexToken::Kind::number;
        return token;
    }

    const std::string& text_;
    const std::string& file_;
    bool withLines_;
    std::size_t pos_ = 0;
    std::size_t lineStart_ = 0;   // where line_ starts in text_
    int line_ = 1;
};

} // namespace

std::string LexToken::describe() const
{
    switch (kind) {
    case Kind::word:
        return "word '" + shortened(text) + "'";
    case Kind::number:
        return "number " + shortened(text);
    case Kind::string:
        return "string \"" + shortened(text) + "\"";
    case Kind::end:
        return text;
    default:
        return "'" + text + "'";
    }
}

std::vector<LexToken> tokenize(const std::string& text, const std::string& file, bool withLines)
{
    return Lexer(text, file, withLines).run();
}

bool isNumber(const std::string& text)
{
    std::string_view s = text;
    if (!s.empty() && s.front() == '+') {
        s.remove_prefix(1);
        if (!s.empty() && s.front() == '-') return false; // "+-1"
    }
    const std::string_view digits = !s.empty() && s.front() == '-' ? s.substr(1) : s;
    if (digits.empty() ||
        !(std::isdigit(static_cast<unsigned char>(digits.front())) || digits.front() == '.'))
        return false;
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc() && end == s.data() + s.size();
}

double toDouble(const std::string& text)
{
    const std::string_view s = withoutPlus(text);
    double value = 0;
    std::from_chars(s.data(), s.data() + s.size(), value);
    return value;
}

bool isWordChar(char c)
{
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u == 0x7f) return false;
    return c != '(' && c != ')' && c != '{' && c != '}' && c != ';' && c != '"';
}

} // namespace sph
