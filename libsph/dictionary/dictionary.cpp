// The dictionary parser: entries `key value;` and `name { ... }`, values and nested lists,
// with errors saying what was expected where; plus parseDictionary and readDictionary.
#include "dictionary/dictionary.hpp"

#include "dictionary/format.hpp"
#include "dictionary/parser.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sph {

namespace {

constexpr int maxDepth = 100;

std::string joinPath(const std::string& path, const std::string& key)
{
    return path.empty() ? key : path + "." + key;
}

Token::Type valueType(LexToken::Kind kind)
{
    switch (kind) {
    case LexToken::Kind::number:
        return Token::Type::number;
    case LexToken::Kind::string:
        return Token::Type::string;
    default:
        return Token::Type::word;
    }
}

// OpenFOAM's directives (#include, #includeEtc, #calc, ...) and $macro substitution: words
// that start with '#' or '$'. "" for any other word.
std::string unsupported(const LexToken& t)
{
    if (t.kind != LexToken::Kind::word || t.text.empty()) return "";
    if (t.text.front() == '#')
        return "the OpenFOAM directive '" + shortened(t.text) +
               "' is not supported; write the entries it would bring into this file itself";
    if (t.text.front() == '$')
        return "the OpenFOAM macro '" + shortened(t.text) + "' is not supported; write the value itself";
    return "";
}

} // namespace

Parser::Parser(const std::string& text, std::string file, bool isFile)
    : tokens_(tokenize(text, file, isFile)), file_(std::move(file))
{
}

void Parser::fail(int line, const std::string& message) const
{
    throw Error(located(file_, line, message));
}

void Parser::enter(int line)
{
    if (++depth_ > maxDepth) fail(line, "nesting deeper than " + std::to_string(maxDepth) + " levels");
}

void Parser::missingSemicolon(const std::string& key, int valueLine, const LexToken& found) const
{
    std::string message = "expected ';' after the value of '" + shortened(key) + "', found " + found.describe();
    if (found.kind != LexToken::Kind::end && found.line > 0 && found.line != valueLine)
        message += " on line " + std::to_string(found.line);
    fail(valueLine, message);
}

void Parser::parseEntries(Dictionary& dict, bool braced, int openLine)
{
    enter(openLine);
    while (true) {
        const LexToken& t = peek();
        if (t.kind == LexToken::Kind::end) {
            if (braced)
                fail(t.line, "unexpected " + t.text + ": '{'" + openedAt(openLine) + " is not closed");
            break;
        }
        if (t.kind == LexToken::Kind::closeBrace) {
            if (!braced) fail(t.line, "unexpected '}' (no '{' is open)");
            next();
            break;
        }
        if (t.kind == LexToken::Kind::semicolon) { // a stray ';' is harmless
            next();
            continue;
        }
        if (t.kind != LexToken::Kind::word) fail(t.line, "expected a key (a word), found " + t.describe());
        if (const std::string why = unsupported(t); !why.empty()) fail(t.line, why);

        const LexToken key = next();
        const LexToken& after = peek();
        Entry entry{key.text, key.line, {}, nullptr};
        if (after.kind == LexToken::Kind::openBrace) {
            const int braceLine = next().line;
            entry.dict = std::make_shared<Dictionary>(file_, joinPath(dict.path(), key.text), key.line);
            parseEntries(*entry.dict, true, braceLine);
        } else {
            entry.tokens = parseValue(key.text, key.line, true);
        }
        dict.add(std::move(entry));
    }
    --depth_;
}

std::vector<Token> Parser::parseValue(const std::string& key, int keyLine, bool requireSemicolon)
{
    std::vector<Token> values;
    int lastLine = keyLine; // where the value so far ends, i.e. where a ';' belongs
    while (true) {
        const LexToken& t = peek();
        switch (t.kind) {
        case LexToken::Kind::semicolon:
            if (values.empty()) fail(t.line, "expected a value or '{' after '" + shortened(key) + "', found ';'");
            next();
            return values;
        case LexToken::Kind::end:
            if (!requireSemicolon && !values.empty()) return values;
            [[fallthrough]];
        case LexToken::Kind::closeBrace:
        case LexToken::Kind::openBrace:
            if (values.empty())
                fail(t.line, "expected a value or '{' after '" + shortened(key) + "', found " + t.describe());
            missingSemicolon(key, lastLine, t);
        default: // a word, number, string or list; a stray ')' is reported by parseItem
            // A value continuing on a new line almost always means the ';' was forgotten:
            // `endTime 1.5` followed by `writeInterval 0.01;`.
            if (!values.empty() && t.line > lastLine) missingSemicolon(key, lastLine, t);
            values.push_back(parseItem(lastLine));
        }
    }
}

Token Parser::parseItem(int& endLine)
{
    const LexToken& t = next();
    endLine = t.line;
    if (t.kind == LexToken::Kind::closeParen) fail(t.line, "unexpected ')' (no '(' is open)");
    if (const std::string why = unsupported(t); !why.empty()) fail(t.line, why);
    if (t.kind != LexToken::Kind::openParen) return Token{valueType(t.kind), t.text, {}, t.line};

    Token list{Token::Type::list, "", {}, t.line};
    enter(t.line);
    while (true) {
        const LexToken& item = peek();
        if (item.kind == LexToken::Kind::closeParen) {
            endLine = next().line;
            break;
        }
        if (item.kind == LexToken::Kind::end)
            fail(item.line, "unexpected " + item.text + ": '('" + openedAt(list.line) + " is not closed");
        if (item.kind == LexToken::Kind::semicolon || item.kind == LexToken::Kind::openBrace ||
            item.kind == LexToken::Kind::closeBrace)
            fail(item.line,
                 "expected ')' to close the list" + openedAt(list.line) + ", found " + item.describe());
        int itemEnd = 0;
        list.items.push_back(parseItem(itemEnd));
    }
    --depth_;
    return list;
}

Entry Parser::parseOverride(const std::string& name, const std::string& path)
{
    Entry entry{name, 0, {}, nullptr};
    const LexToken& first = peek();
    if (first.kind == LexToken::Kind::end) fail(0, "expected a value for '" + name + "', found nothing");
    if (first.kind == LexToken::Kind::openBrace) {
        next();
        entry.dict = std::make_shared<Dictionary>(file_, path, 0);
        parseEntries(*entry.dict, true, 0);
        if (peek().kind == LexToken::Kind::semicolon) next();
    } else {
        entry.tokens = parseValue(name, 0, false);
    }
    if (peek().kind != LexToken::Kind::end)
        fail(0, "expected the end of the value of '" + name + "', found " + peek().describe());
    return entry;
}

Dictionary parseDictionary(const std::string& text, const std::string& file)
{
    Dictionary dict(file, "", 0);
    Parser(text, file, true).parseEntries(dict, false, 0);
    return dict;
}

Dictionary readDictionary(const std::string& path, const std::string& displayName)
{
    const std::string name = displayName.empty() ? path : displayName;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error(located(name, 0, "'" + path + "' is a directory, not a dictionary file"));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(located(name, 0, "cannot open the file '" + path + "'"));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error(located(name, 0, "cannot read the file '" + path + "'"));
    return parseDictionary(text.str(), name);
}

} // namespace sph
