// Dictionary: an OpenFOAM-syntax dictionary (`key value;`, `name { ... }`, comments,
// lists in parentheses) with typed lookup, defaults and errors naming file and line.
#pragma once
#include "core/error.hpp"
#include "core/vec.hpp"

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace sph {

// One value as written: a word, a number, a quoted string or a parenthesised list.
struct Token {
    enum class Type { word, number, string, list };
    Type type = Type::word;
    std::string text;           // word/number text as written; string contents without quotes
    std::vector<Token> items;   // list elements
    int line = 0;

    [[nodiscard]] std::string describe() const;  // "word 'abc'", "number 3", "list of 2", ...
};

class Dictionary;

// One entry: `key value ... ;` (tokens) or `key { ... }` (sub-dictionary).
struct Entry {
    std::string key;
    int line = 0;
    std::vector<Token> tokens;              // empty for a sub-dictionary
    std::shared_ptr<Dictionary> dict;       // non-null for a sub-dictionary
};

class Dictionary {
public:
    Dictionary() = default;
    // `file` is the name used in messages (e.g. "system/controlDict"); `path` the dotted
    // path of this sub-dictionary inside it ("" at top level, "functions.energy" ...).
    Dictionary(std::string file, std::string path, int line);

    [[nodiscard]] const std::string& file() const { return file_; }
    [[nodiscard]] const std::string& path() const { return path_; }
    [[nodiscard]] int line() const { return line_; }

    [[nodiscard]] bool found(const std::string& key) const;
    [[nodiscard]] bool isDict(const std::string& key) const;
    [[nodiscard]] const Entry& entry(const std::string& key) const;   // throws if missing
    [[nodiscard]] std::vector<std::string> keys() const;              // in file order
    [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

    // Typed lookup. Throws sph::Error "<file> line N: expected <what> for '<key>', found <...>"
    // or "<file>: missing key '<key>' in <path>" when absent.
    // Supported T: double, int, long, bool (on/off/true/false/yes/no), std::string (word or
    // quoted string), Vec<2>, Vec<3> (list of exactly D numbers), std::vector<double>,
    // std::vector<std::string> (list of words/strings), std::vector<Vec<2>>, std::vector<Vec<3>>.
    template <class T> [[nodiscard]] T get(const std::string& key) const;
    template <class T> [[nodiscard]] T getOrDefault(const std::string& key, const T& fallback) const
    {
        return found(key) ? get<T>(key) : fallback;
    }
    // So that getOrDefault("startFrom", "latestTime") works without naming std::string.
    [[nodiscard]] std::string getOrDefault(const std::string& key, const char* fallback) const
    {
        return found(key) ? get<std::string>(key) : std::string(fallback);
    }
    [[nodiscard]] const Dictionary& subDict(const std::string& key) const;  // throws if missing/not a dict

    // Unknown keys are errors: throws "unknown key 'endTme' in system/controlDict line 3;
    // did you mean 'endTime'?" (suggestion only when a known key is close).
    void checkKnownKeys(const std::vector<std::string>& known) const;

    // Throws "unknown <what> 'x' in <file> line N; valid <what>s are: (a b c)" unless the
    // word at `key` is one of `valid`. Returns the word.
    [[nodiscard]] std::string getChoice(const std::string& key, const std::vector<std::string>& valid,
                                        const std::string& what) const;

    // Sets (adds or replaces) `dottedKey` ("a.b.c": into sub-dictionaries, created when absent)
    // to the value text parsed as dictionary tokens (e.g. "0.2", "(0 -9.81)", "{ Cs 0.1; }").
    // Messages about the new value name `origin` (e.g. "-set endTime=0.2").
    void set(const std::string& dottedKey, const std::string& valueText, const std::string& origin);

    // Mutation used by the parser.
    void add(Entry e);

    // Error helper: "<file> line <line>: <message>".
    [[noreturn]] void fail(int line, const std::string& message) const;

private:
    [[nodiscard]] const Entry* findEntry(const std::string& key) const;
    [[nodiscard]] Entry* findEntry(const std::string& key);
    [[nodiscard]] std::string qualified(const std::string& key) const;   // "deltaSPH.delta"
    [[nodiscard]] const std::string& sourceOf(const Entry& e) const;     // file or `-set` origin
    [[nodiscard]] bool isHeader(const Entry& e) const;                   // top-level FoamFile
    void replace(Entry e, const std::string& origin);                    // used by set()

    std::string file_;
    std::string path_;
    int line_ = 0;
    std::vector<Entry> entries_;
    std::unordered_map<std::string, std::size_t> index_;   // key -> position in entries_
    std::map<std::string, std::string> origins_;  // key -> origin of entries set by set()
};

// Parses text; `file` is the name used in messages. Throws sph::Error with file and line.
[[nodiscard]] Dictionary parseDictionary(const std::string& text, const std::string& file);
// Reads and parses a file; `displayName` (default: the path as given) names it in messages.
[[nodiscard]] Dictionary readDictionary(const std::string& path, const std::string& displayName = "");

// Edit distance used for "did you mean" suggestions (Damerau-Levenshtein, optimal string alignment).
[[nodiscard]] int editDistance(const std::string& a, const std::string& b);
// The closest candidate within a sensible distance, or "" when none is close.
[[nodiscard]] std::string nearestKey(const std::string& key, const std::vector<std::string>& candidates);

} // namespace sph
