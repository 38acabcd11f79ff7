// Dictionary entries: construction, finding keys, sub-dictionaries, the known-key check
// and getChoice, with messages that name file, line and the nearest valid word.
#include "dictionary/dictionary.hpp"

#include "dictionary/format.hpp"

#include <algorithm>
#include <utility>

namespace sph {

namespace {

const std::string headerKey = "FoamFile";

bool contains(const std::vector<std::string>& words, const std::string& word)
{
    return std::find(words.begin(), words.end(), word) != words.end();
}

} // namespace

Dictionary::Dictionary(std::string file, std::string path, int line)
    : file_(std::move(file)), path_(std::move(path)), line_(line)
{
}

const Entry* Dictionary::findEntry(const std::string& key) const
{
    const auto it = index_.find(key);
    return it == index_.end() ? nullptr : &entries_[it->second];
}

Entry* Dictionary::findEntry(const std::string& key)
{
    return const_cast<Entry*>(std::as_const(*this).findEntry(key));
}

std::string Dictionary::qualified(const std::string& key) const
{
    return path_.empty() ? key : path_ + "." + key;
}

const std::string& Dictionary::sourceOf(const Entry& e) const
{
    const auto it = origins_.find(e.key);
    return it == origins_.end() ? file_ : it->second;
}

bool Dictionary::isHeader(const Entry& e) const
{
    return path_.empty() && e.key == headerKey;
}

bool Dictionary::found(const std::string& key) const
{
    return findEntry(key) != nullptr;
}

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->dict;
}

const Entry& Dictionary::entry(const std::string& key) const
{
    if (const Entry* e = findEntry(key)) return *e;
    std::string message = "missing key '" + key + "'";
    if (!path_.empty()) {
        message += " in sub-dictionary '" + path_ + "'";
        if (line_ > 0) message += " (line " + std::to_string(line_) + ")";
    }
    throw Error(located(file_, 0, message));
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        if (!isHeader(e)) out.push_back(e.key);
    return out;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = entry(key);
    if (!e.dict)
        throw Error(located(sourceOf(e), e.line,
                            "expected a sub-dictionary '" + key + " { ... }' for '" + qualified(key) +
                                "', found " + describeValue(e.tokens)));
    return *e.dict;
}

void Dictionary::checkKnownKeys(const std::vector<std::string>& known) const
{
    for (const Entry& e : entries_) {
        if (isHeader(e) || contains(known, e.key)) continue;
        std::string message = "unknown key '" + shortened(qualified(e.key)) + "' in " + fileLine(sourceOf(e), e.line);
        const std::string nearest = nearestKey(e.key, known);
        if (!nearest.empty()) message += "; did you mean '" + qualified(nearest) + "'?";
        throw Error(message);
    }
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& valid,
                                  const std::string& what) const
{
    const Entry& e = entry(key);
    const std::string validList = parenthesised(valid);
    const bool oneWord = !e.dict && e.tokens.size() == 1 && e.tokens.front().type != Token::Type::list;
    if (!oneWord) {
        const int line = e.tokens.empty() ? e.line : e.tokens.front().line;
        const std::string found = e.dict ? "a sub-dictionary" : describeValue(e.tokens);
        throw Error(
            located(sourceOf(e), line,
                    "expected one of " + validList + " for '" + qualified(key) + "', found " + found));
    }
    const Token& word = e.tokens.front();
    if (contains(valid, word.text)) return word.text;

    std::string message =
        "unknown " + what + " '" + shortened(word.text) + "' in " + fileLine(sourceOf(e), word.line) + "; ";
    const std::string nearest = nearestKey(word.text, valid);
    if (!nearest.empty()) message += "did you mean '" + nearest + "'? ";
    throw Error(message + "valid " + what + "s are: " + validList);
}

void Dictionary::add(Entry e)
{
    if (const Entry* old = findEntry(e.key)) {
        std::string message = "duplicate key '" + shortened(e.key) + "'";
        if (old->line > 0) message += ", already defined at line " + std::to_string(old->line);
        fail(e.line, message);
    }
    index_.emplace(e.key, entries_.size());
    entries_.push_back(std::move(e));
}

void Dictionary::replace(Entry e, const std::string& origin)
{
    origins_[e.key] = origin;
    if (Entry* old = findEntry(e.key)) {
        *old = std::move(e); // keeps the entry's position
    } else {
        index_.emplace(e.key, entries_.size());
        entries_.push_back(std::move(e));
    }
}

void Dictionary::fail(int line, const std::string& message) const
{
    throw Error(located(file_, line, message));
}

} // namespace sph
