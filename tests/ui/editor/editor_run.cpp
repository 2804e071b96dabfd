#include "tests/ui/editor/editor_run.h"

#include "tests/support/scratch_dir.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>

namespace mf::test {

std::filesystem::path editorScratch(const std::string& name) {
    namespace fs = std::filesystem;
    static const ScratchDir scratch("mimicface-editor");  // removed when the test process ends
    const fs::path dir = scratch.path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm", dir / "face.zsm");
    fs::copy_file(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zcm", dir / "face.zcm");
    return dir;
}

namespace {

EditorRun runUnderXvfb(const std::string& command) {
    EditorRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    std::array<char, 4096> buffer;
    while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) run.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

// Xvfb gives the window a display; the settings file stays in the scratch folder.
const std::string kXvfb = "xvfb-run -a -s '-screen 0 1280x800x24' ";

}  // namespace

EditorRun runEditorScript(const std::filesystem::path& model, const std::string& script) {
    const std::filesystem::path dir = model.parent_path();
    const std::filesystem::path scriptPath = dir / "script.txt";
    std::ofstream(scriptPath) << script;
    return runUnderXvfb(kXvfb + "'" + std::string(MIMICFACE_EXE) + "' edit '" + model.string() + "' --script '" +
                        scriptPath.string() + "' --settings '" + (dir / "editor.ini").string() + "' --validate 2>&1");
}

EditorRun runIdleEditor(const std::filesystem::path& model, double idleSeconds, bool movePointer,
                        const std::string& script) {
    const std::filesystem::path dir = model.parent_path();
    std::string scriptOption;
    if (!script.empty()) {
        std::ofstream(dir / "script.txt") << script;
        scriptOption = " --script '" + (dir / "script.txt").string() + "'";
    }
    return runUnderXvfb(kXvfb + "'" + std::string(MIMICFACE_IDLE_PROBE) + "'" + (movePointer ? " --move" : "") + " 2 " +
                        std::to_string(idleSeconds) + " '" + std::string(MIMICFACE_EXE) + "' edit '" + model.string() +
                        "' --settings '" + (dir / "editor.ini").string() + "' --stats '" +
                        (dir / "stats.json").string() + "' --validate" + scriptOption + " 2>&1");
}

long long statsField(const std::filesystem::path& stats, const std::string& key) {
    std::ifstream in(stats);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find("\"" + key + "\":");
    return at == std::string::npos ? -1 : std::stoll(text.substr(at + key.size() + 3));
}

}  // namespace mf::test
