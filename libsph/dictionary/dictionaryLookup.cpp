// Typed lookup Dictionary::get<T>: converts an entry's tokens to numbers, switches, words,
// vectors and lists, saying what was expected and what was found, at the token's line.
#include "dictionary/dictionary.hpp"

#include "dictionary/format.hpp"
#include "dictionary/tokenizer.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

namespace sph {

namespace {

template <class T> struct Tag {
};

// What a key of type T must hold, for "expected <what> for ...".
std::string describeType(Tag<double>)
{
    return "a number";
}
std::string describeType(Tag<int>)
{
    return "an integer";
}
std::string describeType(Tag<long>)
{
    return "an integer";
}
std::string describeType(Tag<bool>)
{
    return "a switch (on/off, true/false, yes/no)";
}
std::string describeType(Tag<std::string>)
{
    return "a word or a quoted string";
}
std::string describeType(Tag<std::vector<double>>)
{
    return "a list of numbers";
}
std::string describeType(Tag<std::vector<std::string>>)
{
    return "a list of words or strings";
}
template <int D> std::string describeType(Tag<Vec<D>>)
{
    return "a vector of " + std::to_string(D) + " numbers";
}
template <int D> std::string describeType(Tag<std::vector<Vec<D>>>)
{
    return "a list of vectors of " + std::to_string(D) + " numbers";
}

// Converts tokens for one key; every failure is "expected <what> for '<key>', found <...>".
class Converter {
  public:
    Converter(const std::string& file, std::string key) : file_(file), key_(std::move(key)) {}

    [[noreturn]] void fail(int line, const std::string& what, const std::string& found) const
    {
        throw Error(located(file_, line, "expected " + what + " for '" + key_ + "', found " + found));
    }

    const Token& single(const Entry& e, const std::string& what) const
    {
        if (e.dict) fail(e.line, what, "a sub-dictionary");
        if (e.tokens.size() != 1)
            fail(e.tokens.empty() ? e.line : e.tokens.front().line, what, describeValue(e.tokens));
        return e.tokens.front();
    }

    double number(const Token& t, const std::string& what, const std::string& where = "") const
    {
        if (t.type != Token::Type::number) fail(t.line, what, t.describe() + where);
        return toDouble(t.text);
    }

    long integer(const Token& t, const std::string& what, long lowest, long highest) const
    {
        const double value = number(t, what);
        std::string_view s = t.text;
        if (s.front() == '+') s.remove_prefix(1);
        long exact = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), exact);
        if (end == s.data() + s.size()) { // written as an integer: exact, or beyond even a long
            if (ec != std::errc() || exact < lowest || exact > highest)
                fail(t.line, what, t.describe() + " (out of range)");
            return exact;
        }
        if (value != std::floor(value)) fail(t.line, what, t.describe());
        // lowest = -2^k is exact as a double but highest = 2^k - 1 need not be (LONG_MAX rounds
        // up to 2^63, which no long holds), so the range ends at -lowest, exclusive.
        if (value < double(lowest) || value >= -double(lowest))
            fail(t.line, what, t.describe() + " (out of range)");
        return static_cast<long>(value);
    }

    const Token& list(const Token& t, const std::string& what) const
    {
        if (t.type != Token::Type::list) fail(t.line, what, t.describe());
        return t;
    }

    template <int D> Vec<D> vec(const Token& t, const std::string& what, const std::string& where = "") const
    {
        if (t.type != Token::Type::list || t.items.size() != D) fail(t.line, what, t.describe() + where);
        Vec<D> v;
        for (int i = 0; i < D; ++i)
            v[i] = number(t.items[i], what,
                          (where.empty() ? " as item " : " as component ") + std::to_string(i + 1) + where);
        return v;
    }

    double convert(const Token& t, Tag<double>) const { return number(t, describeType(Tag<double>{})); }
    int convert(const Token& t, Tag<int>) const
    {
        return static_cast<int>(integer(t, describeType(Tag<int>{}), std::numeric_limits<int>::min(),
                                        std::numeric_limits<int>::max()));
    }
    long convert(const Token& t, Tag<long>) const
    {
        return integer(t, describeType(Tag<long>{}), std::numeric_limits<long>::min(),
                       std::numeric_limits<long>::max());
    }
    bool convert(const Token& t, Tag<bool>) const
    {
        const std::string what = describeType(Tag<bool>{});
        if (t.type == Token::Type::word) {
            if (t.text == "on" || t.text == "true" || t.text == "yes") return true;
            if (t.text == "off" || t.text == "false" || t.text == "no") return false;
        }
        fail(t.line, what, t.describe());
    }
    // A number is accepted as its text: `pressure 0;` is as good an expression as "0".
    std::string convert(const Token& t, Tag<std::string>) const
    {
        if (t.type == Token::Type::list) fail(t.line, describeType(Tag<std::string>{}), t.describe());
        return t.text;
    }
    template <int D> Vec<D> convert(const Token& t, Tag<Vec<D>>) const
    {
        return vec<D>(t, describeType(Tag<Vec<D>>{}));
    }
    std::vector<double> convert(const Token& t, Tag<std::vector<double>>) const
    {
        const std::string what = describeType(Tag<std::vector<double>>{});
        std::vector<double> out;
        for (std::size_t i = 0; i < list(t, what).items.size(); ++i)
            out.push_back(number(t.items[i], what, " as item " + std::to_string(i + 1)));
        return out;
    }
    std::vector<std::string> convert(const Token& t, Tag<std::vector<std::string>>) const
    {
        const std::string what = describeType(Tag<std::vector<std::string>>{});
        std::vector<std::string> out;
        for (std::size_t i = 0; i < list(t, what).items.size(); ++i) {
            const Token& item = t.items[i];
            if (item.type == Token::Type::list)
                fail(item.line, what, item.describe() + " as item " + std::to_string(i + 1));
            out.push_back(item.text);
        }
        return out;
    }
    template <int D> std::vector<Vec<D>> convert(const Token& t, Tag<std::vector<Vec<D>>>) const
    {
        const std::string what = describeType(Tag<std::vector<Vec<D>>>{});
        std::vector<Vec<D>> out;
        for (std::size_t i = 0; i < list(t, what).items.size(); ++i)
            out.push_back(vec<D>(t.items[i], what, " in item " + std::to_string(i + 1)));
        return out;
    }

  private:
    const std::string& file_;
    std::string key_;
};

} // namespace

template <class T> T Dictionary::get(const std::string& key) const
{
    const Entry& e = entry(key);
    const Converter converter(sourceOf(e), qualified(key));
    return converter.convert(converter.single(e, describeType(Tag<T>{})), Tag<T>{});
}

template double Dictionary::get<double>(const std::string&) const;
template int Dictionary::get<int>(const std::string&) const;
template long Dictionary::get<long>(const std::string&) const;
template bool Dictionary::get<bool>(const std::string&) const;
template std::string Dictionary::get<std::string>(const std::string&) const;
template Vec<2> Dictionary::get<Vec<2>>(const std::string&) const;
template Vec<3> Dictionary::get<Vec<3>>(const std::string&) const;
template std::vector<double> Dictionary::get<std::vector<double>>(const std::string&) const;
template std::vector<std::string> Dictionary::get<std::vector<std::string>>(const std::string&) const;
template std::vector<Vec<2>> Dictionary::get<std::vector<Vec<2>>>(const std::string&) const;
template std::vector<Vec<3>> Dictionary::get<std::vector<Vec<3>>>(const std::string&) const;

} // namespace sph
