// Error tests: malformed dictionaries and wrongly typed values, each message checked for
// the file, the line, what was expected and what was found.
#include "dictionary/dictionary.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>

using sph::Dictionary;

namespace {

Dictionary parse(const std::string& text)
{
    return sph::parseDictionary(text, "system/controlDict");
}

} // namespace

TEST_CASE("a missing semicolon is reported where it belongs", "[dictionary][errors]")
{
    // before a closing brace on the same line ...
    REQUIRE_THROWS_WITH(parse("a 1;\nfunctions\n{\n    endTime 1.5 }\n"),
                        "system/controlDict line 4: expected ';' after the value of 'endTime', found '}'");
    // ... on the next line ...
    REQUIRE_THROWS_WITH(
        parse("sub\n{\n    endTime 1.5\n}\n"),
        "system/controlDict line 3: expected ';' after the value of 'endTime', found '}' on line 4");
    // ... before the next entry ...
    REQUIRE_THROWS_WITH(parse("endTime 1.5\nwriteInterval 0.01;\n"),
                        "system/controlDict line 1: expected ';' after the value of 'endTime', found word "
                        "'writeInterval' on line 2");
    // ... and at the end of the file.
    REQUIRE_THROWS_WITH(
        parse("a 1;\nendTime 1.5\n"),
        "system/controlDict line 2: expected ';' after the value of 'endTime', found end of file");
    // A list that continues on another line is no missing ';', but what follows its ')' is.
    REQUIRE_THROWS_WITH(
        parse("g (0\n -9.81)\nc 4;\n"),
        "system/controlDict line 2: expected ';' after the value of 'g', found word 'c' on line 3");
}

TEST_CASE("unclosed braces and parentheses name where they were opened", "[dictionary][errors]")
{
    REQUIRE_THROWS_WITH(
        parse("a 1;\n\nfunctions\n{\n    energy\n    {\n        type energy;\n    }\n// end\n"),
        "system/controlDict line 9: unexpected end of file: '{' opened at line 4 is not closed");
    REQUIRE_THROWS_WITH(
        parse("a 1;\ng (0 -9.81\n\n"),
        "system/controlDict line 3: unexpected end of file: '(' opened at line 2 is not closed");
    REQUIRE_THROWS_WITH(
        parse("points ((1 2) (3 4);\n"),
        "system/controlDict line 1: expected ')' to close the list opened at line 1, found ';'");
    REQUIRE_THROWS_WITH(
        parse("a\n(\n  1 { b 2; }\n);\n"),
        "system/controlDict line 3: expected ')' to close the list opened at line 2, found '{'");
    REQUIRE_THROWS_WITH(
        parse("d { g (1 2 }\n"),
        "system/controlDict line 1: expected ')' to close the list opened at line 1, found '}'");
}

TEST_CASE("stray closing brackets", "[dictionary][errors]")
{
    REQUIRE_THROWS_WITH(parse("a 1;\n}\n"), "system/controlDict line 2: unexpected '}' (no '{' is open)");
    REQUIRE_THROWS_WITH(parse("a 1;\nb 1 2);\n"),
                        "system/controlDict line 2: unexpected ')' (no '(' is open)");
    REQUIRE_THROWS_WITH(parse("a 1;\n)\n"), "system/controlDict line 2: expected a key (a word), found ')'");
}

TEST_CASE("unterminated comments and strings", "[dictionary][errors]")
{
    REQUIRE_THROWS_WITH(parse("a 1;\n/* a comment\n   that never ends\nb 2;\n"),
                        "system/controlDict line 4: unexpected end of file: comment '/*' opened at line 2 is "
                        "not closed (missing '*/')");
    REQUIRE_THROWS_WITH(parse("a 1;\nb \"abc;\nc 2;\n"),
                        "system/controlDict line 2: unterminated string: '\"' opened at line 2 is not closed "
                        "before the end of the line");
    REQUIRE_THROWS_WITH(parse("a \"abc"),
                        Catch::StartsWith("system/controlDict line 1: unterminated string"));
    REQUIRE_THROWS_WITH(parse("a 1; */\n"), "system/controlDict line 1: found '*/' without an opening '/*'");
}

TEST_CASE("keys must be words and be followed by a value or a sub-dictionary", "[dictionary][errors]")
{
    REQUIRE_THROWS_WITH(parse("a 1;\n3 4;\n"),
                        "system/controlDict line 2: expected a key (a word), found number 3");
    REQUIRE_THROWS_WITH(parse("\"a\" 4;\n"),
                        "system/controlDict line 1: expected a key (a word), found string \"a\"");
    REQUIRE_THROWS_WITH(parse("(a) 4;\n"), "system/controlDict line 1: expected a key (a word), found '('");
    REQUIRE_THROWS_WITH(parse("a 1;\nendTime ;\n"),
                        "system/controlDict line 2: expected a value or '{' after 'endTime', found ';'");
    REQUIRE_THROWS_WITH(parse("s { endTime }\n"),
                        "system/controlDict line 1: expected a value or '{' after 'endTime', found '}'");
    REQUIRE_THROWS_WITH(
        parse("a 1;\nendTime"),
        "system/controlDict line 2: expected a value or '{' after 'endTime', found end of file");
    REQUIRE_THROWS_WITH(parse("functions energy { type energy; }\n"),
                        "system/controlDict line 1: expected ';' after the value of 'functions', found '{'");
}

TEST_CASE("duplicate keys name both lines", "[dictionary][errors]")
{
    REQUIRE_THROWS_WITH(parse("endTime 1;\ncfl 0.5;\nendTime 2;\n"),
                        "system/controlDict line 3: duplicate key 'endTime', already defined at line 1");
    REQUIRE_THROWS_WITH(parse("s\n{\n  a 1;\n  a { b 2; }\n}\n"),
                        "system/controlDict line 4: duplicate key 'a', already defined at line 3");
    CHECK_NOTHROW(parse("a 1; s { a 2; }")); // the same key in another dictionary is fine
}

TEST_CASE("bad characters", "[dictionary][errors]")
{
    REQUIRE_THROWS_WITH(parse("a 1;\nb \x01;\n"), "system/controlDict line 2: unexpected character (code 1)");
}

TEST_CASE("wrongly typed values", "[dictionary][errors]")
{
    const Dictionary d = parse("x 1;\n"
                               "endTime abc;\n"
                               "n 3.5;\n"
                               "s (1 2);\n"
                               "g (0 -9.81 0);\n"
                               "les maybe;\n"
                               "two 1 2;\n"
                               "sub { a 1; }\n"
                               "names (p (U));\n"
                               "pts ((1 2) (3 4 5));\n"
                               "pts3 ((1 2 a));\n"
                               "big 3e10;\n"
                               "v (1 x);\n"
                               "nums (1 \"2\");\n");
    REQUIRE_THROWS_WITH(d.get<double>("endTime"),
                        "system/controlDict line 2: expected a number for 'endTime', found word 'abc'");
    REQUIRE_THROWS_WITH(d.get<int>("n"),
                        "system/controlDict line 3: expected an integer for 'n', found number 3.5");
    REQUIRE_THROWS_WITH(d.get<long>("n"),
                        "system/controlDict line 3: expected an integer for 'n', found number 3.5");
    REQUIRE_THROWS_WITH(
        d.get<std::string>("s"),
        "system/controlDict line 4: expected a word or a quoted string for 's', found list of 2");
    REQUIRE_THROWS_WITH(d.get<sph::Vec<2>>("g"),
                        "system/controlDict line 5: expected a vector of 2 numbers for 'g', found list of 3");
    REQUIRE_THROWS_WITH(d.get<sph::Vec<3>>("x"),
                        "system/controlDict line 1: expected a vector of 3 numbers for 'x', found number 1");
    REQUIRE_THROWS_WITH(
        d.get<bool>("les"),
        "system/controlDict line 6: expected a switch (on/off, true/false, yes/no) for 'les', "
        "found word 'maybe'");
    REQUIRE_THROWS_WITH(d.get<double>("two"),
                        "system/controlDict line 7: expected a number for 'two', found 2 values (1 2)");
    REQUIRE_THROWS_WITH(d.get<double>("sub"),
                        "system/controlDict line 8: expected a number for 'sub', found a sub-dictionary");
    REQUIRE_THROWS_WITH(
        d.get<std::vector<std::string>>("names"),
        "system/controlDict line 9: expected a list of words or strings for 'names', found list "
        "of 1 as item 2");
    REQUIRE_THROWS_WITH(
        d.get<std::vector<sph::Vec<2>>>("pts"),
        "system/controlDict line 10: expected a list of vectors of 2 numbers for 'pts', found "
        "list of 3 in item 2");
    REQUIRE_THROWS_WITH(
        d.get<std::vector<sph::Vec<3>>>("pts3"),
        "system/controlDict line 11: expected a list of vectors of 3 numbers for 'pts3', found "
        "word 'a' as component 3 in item 1");
    REQUIRE_THROWS_WITH(
        d.get<int>("big"),
        "system/controlDict line 12: expected an integer for 'big', found number 3e10 (out of range)");
    CHECK(d.get<long>("big") == 30000000000L);
    REQUIRE_THROWS_WITH(
        d.get<sph::Vec<2>>("v"),
        "system/controlDict line 13: expected a vector of 2 numbers for 'v', found word 'x' as item 2");
    REQUIRE_THROWS_WITH(
        d.get<std::vector<double>>("nums"),
        "system/controlDict line 14: expected a list of numbers for 'nums', found string \"2\" as "
        "item 2");
    REQUIRE_THROWS_WITH(d.get<std::vector<double>>("x"),
                        "system/controlDict line 1: expected a list of numbers for 'x', found number 1");
    REQUIRE_THROWS_WITH(
        d.subDict("x"),
        "system/controlDict line 1: expected a sub-dictionary 'x { ... }' for 'x', found number 1");
    REQUIRE_THROWS_WITH(d.getChoice("g", {"a", "b"}, "model"),
                        "system/controlDict line 5: expected one of (a b) for 'g', found list of 3");
}

// 2^63 = 9223372036854775808 is where long ends; as a double it equals double(LONG_MAX), so
// a range check against LONG_MAX let it through to a cast with undefined behaviour (UBSan,
// float-cast-overflow).
TEST_CASE("integers at the ends of long are exact or out of range", "[dictionary][errors]")
{
    const Dictionary d = parse("max 9223372036854775807;\n"
                               "min -9223372036854775808;\n"
                               "past 9223372036854775808;\n"
                               "below -9223372036854775809;\n"
                               "pastFloat 9223372036854775808.0;\n"
                               "pastExp 9.223372036854775808e18;\n"
                               "minFloat -9.223372036854775808e18;\n"
                               "intEnd 2147483648.0;\n");
    CHECK(d.get<long>("max") == std::numeric_limits<long>::max());
    CHECK(d.get<long>("min") == std::numeric_limits<long>::min());
    CHECK(d.get<long>("minFloat") == std::numeric_limits<long>::min());
    REQUIRE_THROWS_WITH(d.get<long>("past"), "system/controlDict line 3: expected an integer for 'past', "
                                             "found number 9223372036854775808 (out of range)");
    REQUIRE_THROWS_WITH(d.get<long>("below"), "system/controlDict line 4: expected an integer for 'below', "
                                              "found number -9223372036854775809 (out of range)");
    REQUIRE_THROWS_WITH(d.get<long>("pastFloat"),
                        "system/controlDict line 5: expected an integer for 'pastFloat', "
                        "found number 9223372036854775808.0 (out of range)");
    REQUIRE_THROWS_WITH(d.get<long>("pastExp"), "system/controlDict line 6: expected an integer for 'pastExp', "
                                                "found number 9.223372036854775808e18 (out of range)");
    REQUIRE_THROWS_WITH(d.get<int>("intEnd"), "system/controlDict line 8: expected an integer for 'intEnd', "
                                              "found number 2147483648.0 (out of range)");
    CHECK(d.get<long>("intEnd") == 2147483648L);
}

TEST_CASE("missing keys name the file and the sub-dictionary", "[dictionary][errors]")
{
    const Dictionary d =
        sph::parseDictionary("model deltaSPH;\n\n\ndeltaSPH\n{\n    funcs { }\n}\n", "system/sphSchemes");
    REQUIRE_THROWS_WITH(d.get<double>("endTime"), "system/sphSchemes: missing key 'endTime'");
    REQUIRE_THROWS_WITH(d.subDict("deltaSPH").get<double>("delta"),
                        "system/sphSchemes: missing key 'delta' in sub-dictionary 'deltaSPH' (line 4)");
    REQUIRE_THROWS_WITH(d.subDict("deltaSPH").subDict("funcs").entry("x"),
                        "system/sphSchemes: missing key 'x' in sub-dictionary 'deltaSPH.funcs' (line 6)");
    REQUIRE_THROWS_WITH(d.subDict("les"), "system/sphSchemes: missing key 'les'");
    REQUIRE_THROWS_WITH(
        d.subDict("deltaSPH").get<double>("funcs"),
        "system/sphSchemes line 6: expected a number for 'deltaSPH.funcs', found a sub-dictionary");
}

TEST_CASE("runaway nesting is an error, not a stack overflow", "[dictionary][errors]")
{
    REQUIRE_THROWS_WITH(parse("a\n" + std::string(100000, '(')),
                        "system/controlDict line 2: nesting deeper than 100 levels");
    std::string braces;
    for (int i = 0; i < 100000; ++i) braces += "a { ";
    REQUIRE_THROWS_WITH(parse(braces), "system/controlDict line 1: nesting deeper than 100 levels");
    CHECK_NOTHROW(parse("a " + std::string(50, '(') + std::string(50, ')') + ";"));
}

TEST_CASE("errors are sph::Error", "[dictionary][errors]")
{
    CHECK_THROWS_AS(parse("a {"), sph::Error);
    CHECK_THROWS_AS(parse("a 1;").get<double>("b"), sph::Error);
}

TEST_CASE("what OpenFOAM users' editors and habits put in a dictionary gets its own message",
          "[dictionary][errors]")
{
    // A UTF-8 byte-order mark at the start is skipped: the first key is 'endTime', not '\xEF\xBB\xBFendTime'.
    const Dictionary bom = parse("\xEF\xBB\xBF" "endTime 1;\nwriteInterval 0.1;\n");
    CHECK(bom.get<double>("endTime") == 1.0);
    CHECK_NOTHROW(bom.checkKnownKeys({"endTime", "writeInterval"}));
    // A non-breaking space (U+00A0) between a key and its value, or inside a value.
    REQUIRE_THROWS_WITH(parse("a 1;\nendTime\xC2\xA0" "1;\n"),
                        "system/controlDict line 2: non-breaking space (U+00A0) at column 8; replace it by an "
                        "ordinary space");
    REQUIRE_THROWS_WITH(parse("g (0 \xC2\xA0-9.81);\n"),
                        "system/controlDict line 1: non-breaking space (U+00A0) at column 6; replace it by an "
                        "ordinary space");
    // OpenFOAM's directives and macros are not supported, and say so.
    REQUIRE_THROWS_WITH(parse("#include \"initialConditions\"\nendTime 1;\n"),
                        "system/controlDict line 1: the OpenFOAM directive '#include' is not supported; write the "
                        "entries it would bring into this file itself");
    REQUIRE_THROWS_WITH(parse("a 1;\n#includeEtc \"caseDicts/setConstraintTypes\"\n"),
                        "system/controlDict line 2: the OpenFOAM directive '#includeEtc' is not supported; write "
                        "the entries it would bring into this file itself");
    REQUIRE_THROWS_WITH(parse("h 0.1;\nL #calc \"2*$h\";\n"),
                        "system/controlDict line 2: the OpenFOAM directive '#calc' is not supported; write the "
                        "entries it would bring into this file itself");
    REQUIRE_THROWS_WITH(parse("h 0.1;\nL $h;\n"),
                        "system/controlDict line 2: the OpenFOAM macro '$h' is not supported; write the value itself");
    REQUIRE_THROWS_WITH(parse("min (0 $h);\n"),
                        "system/controlDict line 1: the OpenFOAM macro '$h' is not supported; write the value itself");
}

TEST_CASE("a directory where a dictionary file should be is an error naming it", "[dictionary][errors]")
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sphFoam-dictionaryDirectory";
    std::filesystem::create_directories(dir / "controlDict");
    REQUIRE_THROWS_WITH(sph::readDictionary((dir / "controlDict").string(), "system/controlDict"),
                        "system/controlDict: '" + (dir / "controlDict").string() +
                            "' is a directory, not a dictionary file");
    std::filesystem::remove_all(dir);
}
