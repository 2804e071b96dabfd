#pragma once
// A small command-line parser for mimicface's subcommands: positionals, --options with values
// (--name VALUE or --name=VALUE) and --flags. Unknown options, missing values and bad numbers are
// usage errors (exit code 2); --help prints the command's usage (exit code 0).

#include <glm/vec3.hpp>

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace mf::cli {

// Thrown for a bad command line; main prints it with the command's usage and exits with 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr int kExitUsage = 2;

class ArgParser {
public:
    ArgParser(std::string command, std::string summary);

    void positional(std::string name, std::string help, std::string* out, bool required = true);
    void option(std::string name, std::string valueName, std::string help, std::string* out);
    void flag(std::string name, std::string help, bool* out);

    // Parses args (without the program and command names). Returns an exit code when the command
    // must stop now (0 after --help, 2 after a usage error, both already printed), else nullopt.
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
