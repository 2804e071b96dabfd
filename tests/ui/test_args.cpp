#include "ui/cli/args.h"

#include <catch2/catch.hpp>

using namespace mf;
using namespace mf::cli;

namespace {
std::vector<std::string> words(std::initializer_list<const char*> list) {
    return {list.begin(), list.end()};
}
}  // namespace

TEST_CASE("options, flags and positionals parse", "[cli][args]") {
    std::string input, mode = "fast";
    bool json = false;
    ArgParser p("demo", "A demo.");
    p.positional("INPUT", "the input", &input);
    p.option("mode", "M", "the mode", &mode);
    p.flag("json", "JSON output", &json);
    const auto args = words({"in.txt", "--mode=slow", "--json"});
    CHECK(!p.parse(args));
    CHECK(input == "in.txt");
    CHECK(mode == "slow");
    CHECK(json);
    CHECK(p.given("mode"));
}

TEST_CASE("a bad command line throws UsageError, --help returns 0", "[cli][args]") {
    std::string input, mode;
    bool json = false;
    auto parser = [&] {
        ArgParser p("demo", "A demo.");
        p.positional("INPUT", "the input", &input);
        p.option("mode", "M", "the mode", &mode);
        p.flag("json", "JSON output", &json);
        return p;
    };
    CHECK_THROWS_WITH(parser().parse(words({"a", "--bogus"})), "unknown option --bogus");
    CHECK_THROWS_WITH(parser().parse(words({"a", "-x"})), "unknown option -x");
    CHECK_THROWS_WITH(parser().parse(words({})), "missing INPUT");
    CHECK_THROWS_WITH(parser().parse(words({"a", "b"})), "unexpected argument 'b'");
    CHECK_THROWS_WITH(parser().parse(words({"a", "--mode"})), "option --mode needs a value M");
    CHECK_THROWS_WITH(parser().parse(words({"a", "--json=1"})), "option --json takes no value");
    CHECK_THROWS_WITH(parser().parse(words({"a", "--json", "--json"})), "option --json given twice");
    CHECK(parser().parse(words({"--help"})) == 0);
    CHECK(parser().usage().find("--mode M") != std::string::npos);
}

TEST_CASE("runCommand turns usage errors and failures into exit codes 2 and 1", "[cli][args]") {
    CHECK(runCommand("demo", [] { return 0; }) == 0);
    CHECK(runCommand("demo", [] { return 3; }) == 3);
    CHECK(runCommand("demo", []() -> int { throw UsageError("--n: 'x' is not an integer"); }) == kExitUsage);
    CHECK(runCommand("demo", []() -> int { throw Failure("face.zsm: no such file"); }) == kExitFailure);
    CHECK(runCommand("demo", [] { return take(Result<int>(7)); }) == 7);
    CHECK(runCommand("demo", [] { return take(Result<int>(Error{"bad"})); }) == kExitFailure);
    CHECK(runCommand("demo", [] {
              check(Status{});
              return 0;
          }) == 0);
    CHECK(runCommand("demo", [] {
              check(Status(Error{"bad"}));
              return 0;
          }) == kExitFailure);
}

TEST_CASE("value converters reject malformed values", "[cli][args]") {
    CHECK(parseDouble("-1.5e3", "--x") == -1500.0);
    CHECK(parseDouble("-3", "--x") == -3.0);
    CHECK_THROWS_WITH(parseDouble("1.5x", "--x"), "--x: '1.5x' is not a finite number");
    CHECK_THROWS_WITH(parseDouble("nan", "--x"), "--x: 'nan' is not a finite number");
    CHECK(parseInteger("42", "--n", 1, 100) == 42);
    CHECK_THROWS_WITH(parseInteger("0", "--n", 1, 100), "--n: 0 is outside [1, 100]");
    CHECK_THROWS_WITH(parseInteger("4.2", "--n", 1, 100), "--n: '4.2' is not an integer");
    CHECK(parseVec3("1,-2,3.5", "--t0") == glm::dvec3(1, -2, 3.5));
    CHECK_THROWS_WITH(parseVec3("1,2", "--t0"), "--t0: expected x,y,z, got '1,2'");
    CHECK_THROWS_WITH(parseVec3("1,2,3,4", "--t0"), "--t0: expected x,y,z, got '1,2,3,4'");
    static constexpr const char* choices[] = {"a", "b"};
    CHECK(parseChoice("b", "--c", choices) == "b");
    CHECK_THROWS_WITH(parseChoice("z", "--c", choices), "--c: 'z' is not one of a|b");
}
