#pragma once
// The subcommands of the mimicface executable. Each takes its arguments (after the command name)
// and returns the process exit code: 0 success, 1 failure, 2 usage error.

#include <span>
#include <string>

namespace mf::cli {

using CommandArgs = std::span<const std::string>;

int runFitCurve(CommandArgs args);
int runCheck(CommandArgs args);
int runBench(CommandArgs args);
int benchGpu(CommandArgs args);  // mimicface bench gpu
int benchPlayback(CommandArgs args);  // mimicface bench playback
int benchShape(CommandArgs args);     // mimicface bench shape
int runPlay(CommandArgs args);
// mimicface export --gltf (ui/cmd_export_gltf.cpp): its own options, reached from runExport.
bool exportWantsGltf(CommandArgs args);
int exportGltf(CommandArgs args);
int runRender(CommandArgs args);
int runExport(CommandArgs args);
int runEval(CommandArgs args);
int runDetect(CommandArgs args);
int runDetectEval(CommandArgs args);
int runBuildGeneric(CommandArgs args);
int runBuildExpressions(CommandArgs args);
int runBuildIdentities(CommandArgs args);
int runShape(CommandArgs args);       // ui/cmd_shape.cpp
int runRandomFace(CommandArgs args);
int runFidelity(CommandArgs args);
int runEdit(CommandArgs args);  // the editor window

}  // namespace mf::cli
