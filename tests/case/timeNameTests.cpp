// Time-folder names: shortest exact decimals, round trip, rejection of non-numbers.
#include "case/timeName.hpp"

#include <catch2/catch.hpp>

using sph::parseTimeName;
using sph::timeName;

TEST_CASE("time names are the shortest exact decimal", "[time]")
{
    CHECK(timeName(0.0) == "0");
    CHECK(timeName(0.05) == "0.05");
    CHECK(timeName(0.1 + 0.2) == "0.3");
    CHECK(timeName(3 * 0.1) == "0.3");
    CHECK(timeName(1.25) == "1.25");
    CHECK(timeName(2.0) == "2");
    CHECK(timeName(10.0) == "10");
    CHECK(timeName(1e-4) == "0.0001");
    CHECK(timeName(123.456) == "123.456");
    CHECK(timeName(0.1 * 7) == "0.7");
    CHECK(timeName(-0.0) == "0");
}

TEST_CASE("accumulated write times give clean names", "[time]")
{
    double t = 0.0;
    for (int k = 1; k <= 100; ++k) {
        t += 0.01;
        const std::string name = timeName(t);
        CHECK(name.size() <= 4);
        CHECK(*parseTimeName(name) == Approx(k * 0.01).epsilon(1e-12));
    }
}

TEST_CASE("time names parse back, other folder names do not", "[time]")
{
    CHECK(*parseTimeName("0.05") == 0.05);
    CHECK(*parseTimeName("0") == 0.0);
    CHECK(*parseTimeName("1e-3") == 1e-3);
    CHECK_FALSE(parseTimeName("system"));
    CHECK_FALSE(parseTimeName("constant"));
    CHECK_FALSE(parseTimeName("0.1abc"));
    CHECK_FALSE(parseTimeName(""));
    CHECK_FALSE(parseTimeName("postProcessing"));
}
