#pragma once
// Runs the real editor window under Xvfb with an edit script: the same binary
// and code paths a user gets, driven by `mimicface edit --script`, with validation on.

#include <filesystem>
#include <string>

namespace mf::test {

struct EditorRun {
    int exitCode = -1;
    std::string output;  // stdout and stderr
};

// A fresh folder holding copies of the generic face (face.zsm, face.zcm), unique per process.
std::filesystem::path editorScratch(const std::string& name);
// Writes `script` next to the model and runs `mimicface edit MODEL --script ... --validate`.
EditorRun runEditorScript(const std::filesystem::path& model, const std::string& script);

// Runs `mimicface edit MODEL --validate --stats DIR/stats.json` (with `script` when not empty) under
// Xvfb through tests/ui/editor/idle_probe.cpp: after start-up it idles for `idleSeconds`, then
// optionally takes pointer motion over the window, and is closed as a user closes a window.
EditorRun runIdleEditor(const std::filesystem::path& model, double idleSeconds, bool movePointer,
                        const std::string& script = {});
// A whole-number field of the JSON statistics the editor wrote (-1 when absent).
long long statsField(const std::filesystem::path& stats, const std::string& key);

}  // namespace mf::test
