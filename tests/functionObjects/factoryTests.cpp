// Tests of makeFunctionObjects: no `functions`, every type built with its file, and the error
// messages (unknown type with the valid list, unknown key, missing type, bad entries).
#include "case/caseDirectory.hpp"
#include "core/error.hpp"
#include "dictionary/dictionary.hpp"
#include "functionObjects/functionObject.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <string>

using namespace sph;
namespace fs = std::filesystem;

namespace {

struct TempCase {
    fs::path root;
    TempCase()
    {
        std::random_device rd;
        root = fs::temp_directory_path() / ("sphFoam-factory-" + std::to_string(rd()));
        fs::remove_all(root);
    }
    ~TempCase() { fs::remove_all(root); }
};

auto make2(const std::string& text, const TempCase& c, double startTime = 0.0)
{
    return makeFunctionObjects<2>(parseDictionary(text, "system/controlDict"), CaseDirectory(c.root), startTime);
}

} // namespace

TEST_CASE("factory: no functions sub-dictionary gives no objects", "[functionObjects][factory]")
{
    const TempCase c;
    CHECK(make2("endTime 1;\n", c).empty());
    CHECK(make2("functions { }\n", c).empty());
    CHECK_FALSE(fs::exists(c.root / "postProcessing"));
}

TEST_CASE("factory: every type is built, named by its key, with its file in the start-time folder", "[functionObjects][factory]")
{
    const TempCase c;
    const auto objects = make2("functions\n{\n"
                               "    wallProbe { type probes; points ((1.61 0.06) (0.5 0.1)); fields (p u); }\n"
                               "    mass { type conservation; writeInterval 0.01; }\n"
                               "    energy { type energy; }\n"
                               "    surge { type front; direction (1 0); }\n"
                               "}\n",
                               c, 0.3);
    REQUIRE(objects.size() == 4);
    CHECK(objects[0]->name() == "wallProbe");
    CHECK(objects[3]->name() == "surge");
    for (const char* name : {"wallProbe", "mass", "surge"})
        CHECK(fs::exists(c.root / "postProcessing" / name / "0.3" / (std::string(name) + ".dat")));
    // energy's columns depend on the model's terms: its file is opened at the first execute
    // (tests/functionObjects/balanceTests.cpp), in the same start-time folder.
    CHECK(objects[2]->name() == "energy");
    CHECK(objects[2]->stageObserver() != nullptr);
    CHECK(objects[0]->stageObserver() == nullptr);
    const auto three = makeFunctionObjects<3>(
        parseDictionary("functions { p { type probes; points ((0 0 0)); } f { type front; direction (0 0 1); } }",
                        "system/controlDict"),
        CaseDirectory(c.root), 0.0);
    CHECK(three.size() == 2);
}

TEST_CASE("factory: `enabled false` leaves an entry out, as in OpenFOAM", "[functionObjects][factory]")
{
    const TempCase c;
    const auto objects = make2("functions\n{\n"
                               "    energy { type energy; enabled false; }\n"
                               "    mass { type conservation; enabled true; }\n"
                               "    p { type probes; points ((0 0)); enabled off; }\n"
                               "}\n",
                               c);
    REQUIRE(objects.size() == 1);
    CHECK(objects[0]->name() == "mass");
    CHECK_FALSE(fs::exists(c.root / "postProcessing" / "p"));
    CHECK_THROWS_WITH(make2("functions\n{\n    m { type conservation; enabled maybe; }\n}\n", c),
                      Catch::Contains("functions.m.enabled") && Catch::Contains("line 3"));
}

TEST_CASE("factory: an unknown type lists the valid types", "[functionObjects][factory]")
{
    const TempCase c;
    CHECK_THROWS_WITH(make2("functions\n{\n    p { type prbes; }\n}\n", c),
                      Catch::Contains("unknown function object type 'prbes' in system/controlDict line 3") &&
                          Catch::Contains("did you mean 'probes'") &&
                          Catch::Contains("valid function object types are: (probes conservation energy front)"));
}

TEST_CASE("factory: unknown keys, a missing type and entries that are not dictionaries are errors", "[functionObjects][factory]")
{
    const TempCase c;
    CHECK_THROWS_WITH(make2("functions\n{\n    p { type probes; points ((0 0)); feilds (p); }\n}\n", c),
                      Catch::Contains("unknown key 'functions.p.feilds' in system/controlDict line 3") &&
                          Catch::Contains("did you mean 'functions.p.fields'"));
    CHECK_THROWS_WITH(make2("functions { e { type energy; direction (1 0); } }\n", c),
                      Catch::Contains("unknown key 'functions.e.direction'"));
    CHECK_THROWS_WITH(make2("functions { e { writeInterval 0.1; } }\n", c),
                      Catch::Contains("missing key 'type'") && Catch::Contains("functions.e"));
    CHECK_THROWS_WITH(make2("functions { e energy; }\n", c), Catch::Contains("expected a sub-dictionary"));
    CHECK_THROWS_WITH(make2("functions 3;\n", c), Catch::Contains("expected a sub-dictionary"));
}

TEST_CASE("factory: bad values name their line", "[functionObjects][factory]")
{
    const TempCase c;
    CHECK_THROWS_WITH(make2("functions\n{\n    p { type probes;\n        points ((0 0) (1 2 3)); }\n}\n", c),
                      Catch::Contains("system/controlDict line 4") && Catch::Contains("item 2"));
    CHECK_THROWS_WITH(make2("functions\n{\n    p { type probes; points ((0 0)); fields (p rho); }\n}\n", c),
                      Catch::Contains("line 3") && Catch::Contains("unknown probe field 'rho'") &&
                          Catch::Contains("valid fields are: (p u)"));
    CHECK_THROWS_WITH(make2("functions { p { type probes; points (); } }\n", c), Catch::Contains("no points"));
    CHECK_THROWS_WITH(make2("functions { p { type probes; } }\n", c), Catch::Contains("missing key 'points'"));
    CHECK_THROWS_WITH(make2("functions\n{\n    e { type energy; writeInterval 0; }\n}\n", c),
                      Catch::Contains("line 3") && Catch::Contains("writeInterval"));
    CHECK_THROWS_WITH(make2("functions { f { type front; direction (0 0); } }\n", c), Catch::Contains("non-zero"));
    CHECK_THROWS_WITH(make2("functions { f { type front; direction (1 0 0); } }\n", c),
                      Catch::Contains("expected a vector of 2 numbers"));
}
