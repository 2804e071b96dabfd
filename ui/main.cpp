// mimicface: one executable, many subcommands (mimicface --help lists them).

#include "ui/cli/args.h"
#include "ui/commands.h"

#include <cstdio>
#include <string>
#include <vector>

namespace {

struct Command {
    const char* name;
    const char* summary;
    int (*run)(mf::cli::CommandArgs);
};

constexpr Command kCommands[] = {
    {"edit", "Open the editor window on a face model (the default with no command)", mf::cli::runEdit},
    {"fit-curve", "Fit a cubic NURBS curve through data points (reverse computation)", mf::cli::runFitCurve},
    {"build-generic", "Build the generic face (ZCM curves, ZSM surfaces) from a scan and its segmentation",
     mf::cli::runBuildGeneric},
    {"build-expressions", "Fit the expression units (control-net deltas) to a scan's expression shapes",
     mf::cli::runBuildExpressions},
    {"fidelity", "Measure a surface model against a scan (RMS, max) and its boundaries (G0, G1)", mf::cli::runFidelity},
    {"check", "Validate a ZCM curve model or ZSM surface model file", mf::cli::runCheck},
    {"bench", "Run a benchmark and print its figures (cpu-eval, fit, gpu, playback)", mf::cli::runBench},
    {"render", "Render a surface model headless to a PNG (Vulkan), optionally posed, with curves and nets",
     mf::cli::runRender},
    {"play", "Play a Live Link Face capture on the face, headless, to PNG frames (and MP4)", mf::cli::runPlay},
    {"export", "Write a surface model as an OBJ mesh, binary glTF, or STEP, IGES, OBJ free-form NURBS",
     mf::cli::runExport},
    {"eval", "Evaluate a surface (point, derivatives, normal) or a curve at a parameter", mf::cli::runEval},
    {"detect", "Detect faces in a colour photo (skin colour + eye pair, chapter 4)", mf::cli::runDetect},
    {"detect-eval", "Evaluate face detection on an annotated photo set, optionally against Haar",
     mf::cli::runDetectEval},
};

void printHelp(std::FILE* out) {
    std::fputs(
        "usage: mimicface <command> [arguments]\n\n"
        "MimicFace: author and animate a generic 3D human face made of NURBS.\n\n"
        "commands:\n",
        out);
    for (const Command& c : kCommands) std::fprintf(out, "  %-17s %s\n", c.name, c.summary);
    std::fputs("\nmimicface <command> --help describes a command.\n", out);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) return mf::cli::runCommand("edit", [] { return mf::cli::runEdit({}); });  // the generic face
    const std::string& name = args.front();
    if (name == "--help" || name == "-h" || name == "help") {
        printHelp(stdout);
        return 0;
    }
    if (name == "--version") {
        std::puts("mimicface 0.1.0");
        return 0;
    }
    for (const Command& c : kCommands)
        if (name == c.name)
            return mf::cli::runCommand(name, [&] { return c.run(mf::cli::CommandArgs(args).subspan(1)); });
    std::fprintf(stderr, "mimicface: unknown command '%s'\n\n", name.c_str());
    printHelp(stderr);
    return mf::cli::kExitUsage;
}
