// Lookups of every type on every entry, and the render / set round trip.
#include "exerciseDictionary.hpp"

#include "fuzzInputs.hpp"

#include "dictionary/format.hpp"

#include <string>
#include <vector>

namespace sphFuzz {

namespace {

// A lookup may fail only with a clean sph::Error.
template <class F> void tolerated(F&& lookup)
{
    try {
        lookup();
    } catch (const sph::Error&) {
    }
}

// getOrDefault is get for a key that is there, so it is only worth trying on missing keys.
template <class T> void lookUp(const sph::Dictionary& dict, const std::string& key)
{
    tolerated([&] { static_cast<void>(dict.found(key) ? dict.get<T>(key) : dict.getOrDefault<T>(key, T())); });
}

void lookUpAllTypes(const sph::Dictionary& dict, const std::string& key)
{
    lookUp<double>(dict, key);
    lookUp<int>(dict, key);
    lookUp<long>(dict, key);
    lookUp<bool>(dict, key);
    lookUp<std::string>(dict, key);
    lookUp<sph::Vec<2>>(dict, key);
    lookUp<sph::Vec<3>>(dict, key);
    lookUp<std::vector<double>>(dict, key);
    lookUp<std::vector<std::string>>(dict, key);
    lookUp<std::vector<sph::Vec<2>>>(dict, key);
    lookUp<std::vector<sph::Vec<3>>>(dict, key);
    tolerated([&] { static_cast<void>(dict.getChoice(key, {"deltaSPH", "riemannSPH", "on", "1"}, "model")); });
    tolerated([&] { static_cast<void>(dict.subDict(key)); });
}

bool sameTokens(const std::vector<sph::Token>& a, const std::vector<sph::Token>& b);

bool sameToken(const sph::Token& a, const sph::Token& b)
{
    if (a.type != b.type || a.text != b.text || a.items.size() != b.items.size()) return false;
    for (std::size_t i = 0; i < a.items.size(); ++i)
        if (!sameToken(a.items[i], b.items[i])) return false;
    return true;
}

bool sameTokens(const std::vector<sph::Token>& a, const std::vector<sph::Token>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!sameToken(a[i], b[i])) return false;
    return true;
}

std::string rendered(const std::vector<sph::Token>& tokens)
{
    std::string out;
    for (const sph::Token& t : tokens)
        out += (out.empty() ? "" : " ") + sph::renderToken(t);
    return out;
}

// What set() promises: a value written as the file writes it reads back unchanged. A key
// with a '.' is a dotted path for set(), so it is not one entry there.
void roundTrip(const sph::Dictionary& dict)
{
    sph::Dictionary copy = dict;
    for (const sph::Entry& e : dict.entries()) {
        if (e.dict || e.key.find('.') != std::string::npos) continue;
        const std::string text = rendered(e.tokens);
        try {
            copy.set(e.key, text, "-set " + e.key + "=" + text);
        } catch (const sph::Error& error) {
            throw FuzzFinding("set('" + e.key + "', '" + text + "') of a parsed value failed: " + error.what());
        }
        if (!sameTokens(copy.entry(e.key).tokens, e.tokens))
            throw FuzzFinding("set('" + e.key + "', '" + text + "') read back different tokens");
    }
}

} // namespace

void exerciseDictionary(const sph::Dictionary& dict)
{
    for (const std::string& key : dict.keys()) {
        if (!dict.found(key)) throw FuzzFinding("keys() lists '" + key + "' but found() denies it");
        lookUpAllTypes(dict, key);
        if (dict.isDict(key)) exerciseDictionary(dict.subDict(key));
    }
    lookUpAllTypes(dict, "endTime"); // usually missing
    tolerated([&] { dict.checkKnownKeys({"endTime", "writeInterval", "model", "functions", "FoamFile"}); });
    roundTrip(dict);
}

} // namespace sphFuzz
