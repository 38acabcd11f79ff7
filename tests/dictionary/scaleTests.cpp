// Dictionaries far larger than any case needs: parsing is linear in the number of keys, and
// error lines cut a huge token to its start and its length instead of echoing it whole.
#include "dictionary/dictionary.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <string>

namespace {

std::string manyKeys(int count)
{
    std::string text;
    for (int k = 0; k < count; ++k)
        text += "key" + std::to_string(k) + " " + std::to_string(k) + ";\n";
    return text;
}

double secondsToParse(const std::string& text)
{
    const auto start = std::chrono::steady_clock::now();
    const sph::Dictionary d = sph::parseDictionary(text, "system/big");
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    CHECK(d.entries().size() > 0);
    return spent.count();
}

} // namespace

TEST_CASE("parsing 160 000 keys takes well under 3 s (a quadratic parser took 30 s)", "[dictionary][scale]")
{
    const std::string text = manyKeys(160000);
    const double seconds = secondsToParse(text);
    INFO("160 000 keys parsed in " << seconds << " s");
    CHECK(seconds < 3.0);
    const sph::Dictionary d = sph::parseDictionary(text, "system/big");
    CHECK(d.get<int>("key159999") == 159999);
    // Duplicates are still found among them.
    REQUIRE_THROWS_WITH(sph::parseDictionary(text + "key7 1;\n", "system/big"),
                        "system/big line 160001: duplicate key 'key7', already defined at line 8");
}

TEST_CASE("an error line cuts a huge token to 80 characters, '...' and its length", "[dictionary][scale]")
{
    const std::string huge(10'000'000, 'a');
    const std::string cut = std::string(80, 'a') + "... (10000000 characters)";
    // A huge value in a message ...
    REQUIRE_THROWS_WITH(sph::parseDictionary("a 1\n" + huge + ";\n", "system/big"),
                        "system/big line 1: expected ';' after the value of 'a', found word '" + cut + "' on line 2");
    // ... a huge key in the parser's messages and in the unknown-key check.
    REQUIRE_THROWS_WITH(sph::parseDictionary(huge + ";\n", "system/big"),
                        "system/big line 1: expected a value or '{' after '" + cut + "', found ';'");
    const sph::Dictionary d = sph::parseDictionary("endTime 1;\n" + huge + " 2;\n", "system/big");
    REQUIRE_THROWS_WITH(d.checkKnownKeys({"endTime"}), "unknown key '" + cut + "' in system/big line 2");
    REQUIRE_THROWS_WITH(sph::parseDictionary("x " + huge + ";\n", "system/big").get<double>("x"),
                        "system/big line 1: expected a number for 'x', found word '" + cut + "'");
}
