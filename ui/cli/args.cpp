#include "ui/cli/args.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mf::cli {

ArgParser::ArgParser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

void ArgParser::positional(std::string name, std::string help, std::string* out, bool required) {
    positionals_.push_back({std::move(name), {}, std::move(help), out, nullptr, required});
}

void ArgParser::option(std::string name, std::string valueName, std::string help, std::string* out) {
    options_.push_back({std::move(name), std::move(valueName), std::move(help), out, nullptr});
}

void ArgParser::flag(std::string name, std::string help, bool* out) {
    options_.push_back({std::move(name), {}, std::move(help), nullptr, out});
}

ArgParser::Spec* ArgParser::findOption(const std::string& name) {
    for (Spec& s : options_)
        if (s.name == name) return &s;
    return nullptr;
}

bool ArgParser::given(const std::string& name) const {
    for (const Spec& s : options_)
        if (s.name == name) return s.seen;
    return false;
}

std::string ArgParser::usage() const {
    std::ostringstream out;
    out << "usage: mimicface " << command_;
    for (const Spec& p : positionals_) out << (p.required ? " " : " [") << p.name << (p.required ? "" : "]");
    if (!options_.empty()) out << " [options]";
    out << "\n\n" << summary_ << "\n";
    if (!positionals_.empty() || !options_.empty()) out << "\n";
    for (const Spec& p : positionals_) out << "  " << p.name << "\n      " << p.help << "\n";
    for (const Spec& o : options_) {
        out << "  --" << o.name;
        if (!o.valueName.empty()) out << " " << o.valueName;
        out << "\n      " << o.help << "\n";
    }
    out << "  --help\n      Show this help.\n";
    return out.str();
}

void ArgParser::parseOrThrow(std::span<const std::string> args) {
    size_t nextPositional = 0;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.size() > 2 && arg.starts_with("--")) {
            std::string name = arg.substr(2);
            std::optional<std::string> inlineValue;
            if (auto eq = name.find('='); eq != std::string::npos) {
                inlineValue = name.substr(eq + 1);
                name.resize(eq);
            }
            Spec* spec = findOption(name);
            if (!spec) throw UsageError("unknown option --" + name);
            if (spec->seen) throw UsageError("option --" + name + " given twice");
            spec->seen = true;
            if (spec->flag) {
                if (inlineValue) throw UsageError("option --" + name + " takes no value");
                *spec->flag = true;
            } else if (inlineValue) {
                *spec->text = *inlineValue;
            } else {
                if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value " + spec->valueName);
                *spec->text = args[++i];
            }
        } else if (arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])) &&
                   arg[1] != '.') {
            throw UsageError("unknown option " + arg);
        } else {
            if (nextPositional >= positionals_.size()) throw UsageError("unexpected argument '" + arg + "'");
            Spec& p = positionals_[nextPositional++];
            *p.text = arg;
            p.seen = true;
        }
    }
    for (const Spec& p : positionals_)
        if (p.required && !p.seen) throw UsageError("missing " + p.name);
}

std::optional<int> ArgParser::parse(std::span<const std::string> args) {
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") {
            std::fputs(usage().c_str(), stdout);
            return 0;
        }
    }
    parseOrThrow(args);
    return std::nullopt;
}

int runCommand(const std::string& command, const std::function<int()>& run) {
    try {
        return run();
    } catch (const UsageError& e) {
        std::fprintf(stderr, "mimicface %s: %s\n(mimicface %s --help lists the options)\n", command.c_str(), e.what(),
                     command.c_str());
        return kExitUsage;
    } catch (const Failure& e) {
        std::fprintf(stderr, "mimicface %s: %s\n", command.c_str(), e.what());
        return kExitFailure;
    }
}

double parseDouble(const std::string& text, const std::string& what) {
    double value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value))
        throw UsageError(what + ": '" + text + "' is not a finite number");
    return value;
}

long parseInteger(const std::string& text, const std::string& what, long min, long max) {
    long value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end) throw UsageError(what + ": '" + text + "' is not an integer");
    if (value < min || value > max)
        throw UsageError(what + ": " + text + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return value;
}

glm::dvec3 parseVec3(const std::string& text, const std::string& what) {
    glm::dvec3 v;
    size_t start = 0;
    for (int k = 0; k < 3; ++k) {
        size_t comma = text.find(',', start);
        if ((k < 2) != (comma != std::string::npos)) throw UsageError(what + ": expected x,y,z, got '" + text + "'");
        v[k] = parseDouble(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), what);
        start = comma + 1;
    }
    return v;
}

std::string parseChoice(const std::string& text, const std::string& what, std::span<const char* const> choices) {
    std::string list;
    for (const char* c : choices) {
        if (text == c) return text;
        if (!list.empty()) list += '|';
        list += c;
    }
    throw UsageError(what + ": '" + text + "' is not one of " + list);
}

}  // namespace mf::cli
