#pragma once
// A small command-line parser for mimicface's subcommands: positionals, --options with values
// (--name VALUE or --name=VALUE) and --flags; --help prints the command's usage (exit code 0).
//
// The one convention of every subcommand for errors: a bad command line (unknown options, missing
// values, bad numbers) throws UsageError, exit code 2; anything that fails once the arguments are
// good (a missing file, a malformed model, no Vulkan device) throws Failure, exit code 1. Only
// runCommand (ui/main.cpp's dispatch) prints them, as "mimicface COMMAND: message".

#include "core/util/result.h"

#include <glm/vec3.hpp>

#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace mf::cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// The value of a result, or a Failure with its error's message.
template <class T>
T take(Result<T> result) {
    if (!result) throw Failure(result.error().message);
    return std::move(*result);
}

// Nothing, or a Failure with the status' message.
inline void check(const Status& status) {
    if (!status) throw Failure(status.message());
}

// Runs a subcommand: its exit code, or the exit code of the UsageError or Failure it threw, which is
// printed to stderr as "mimicface COMMAND: message".
int runCommand(const std::string& command, const std::function<int()>& run);

class ArgParser {
public:
    ArgParser(std::string command, std::string summary);

    void positional(std::string name, std::string help, std::string* out, bool required = true);
    void option(std::string name, std::string valueName, std::string help, std::string* out);
    void flag(std::string name, std::string help, bool* out);

    // Parses args (without the program and command names): 0 after --help (the usage printed), else
    // nullopt; a bad command line throws UsageError.
    std::optional<int> parse(std::span<const std::string> args);

    // Whether an option was given on the command line.
    bool given(const std::string& name) const;
    std::string usage() const;
    const std::string& command() const { return command_; }

private:
    struct Spec {
        std::string name, valueName, help;
        std::string* text = nullptr;
        bool* flag = nullptr;
        bool required = false;
        bool seen = false;
    };
    void parseOrThrow(std::span<const std::string> args);
    Spec* findOption(const std::string& name);

    std::string command_, summary_;
    std::vector<Spec> positionals_, options_;
};

// Value converters: throw UsageError naming the option and the expected form.
double parseDouble(const std::string& text, const std::string& what);
long parseInteger(const std::string& text, const std::string& what, long min, long max);
glm::dvec3 parseVec3(const std::string& text, const std::string& what);
std::string parseChoice(const std::string& text, const std::string& what, std::span<const char* const> choices);

}  // namespace mf::cli
