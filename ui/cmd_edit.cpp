// mimicface edit: the editor window (also what `mimicface` with no arguments opens).

#include "ui/cli/args.h"
#include "ui/commands.h"
#include "ui/editor/editor.h"

#include <cstdio>

namespace mf::cli {

int runEdit(CommandArgs args) {
    std::string modelPath, script, settings, stats, device, size = "1280x720", vsync;
    bool validate = false;
    ArgParser parser("edit",
                     "Opens the editor window on a face model (.zsm surfaces or .zcm curves; the model of the other\n"
                     "kind with the same name beside it opens too). MODEL defaults to the generic face,\n" +
                         std::string(MIMICFACE_GENERIC_FACE_ZSM) +
                         ".\nNeeds a display; without one, use `mimicface render`, or run under xvfb-run.");
    parser.positional("MODEL", "a .zsm or .zcm face model (default: the generic face)", &modelPath, false);
    parser.option("script", "FILE", "run an edit script (select, drag, save, screenshot, quit, ...)", &script);
    parser.option("size", "WxH", "window size (default 1280x720)", &size);
    parser.option("settings", "FILE", "view options file (default ~/.config/mimicface/editor.ini)", &settings);
    parser.option("stats", "FILE.json", "write frame-time statistics here at exit", &stats);
    parser.option("vsync", "on|off", "override the saved vsync setting", &vsync);
    parser.option("device", "NAME|INDEX", "Vulkan device (default: MIMICFACE_DEVICE, else the best GPU)", &device);
    parser.flag("validate", "enable the Vulkan validation layers; any error fails the exit status", &validate);
    if (auto exit = parser.parse(args)) return *exit;

    EditorOptions options;
    const size_t x = size.find('x');
    if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + size + "'");
    options.width = static_cast<int>(parseInteger(size.substr(0, x), "--size width", 64, 8192));
    options.height = static_cast<int>(parseInteger(size.substr(x + 1), "--size height", 64, 8192));
    if (!vsync.empty() && vsync != "on" && vsync != "off") throw UsageError("--vsync: expected on or off");
    if (!vsync.empty()) options.vsync = vsync == "on";
    options.modelPath = modelPath.empty() ? MIMICFACE_GENERIC_FACE_ZSM : modelPath;
    options.scriptPath = script;
    options.settingsPath = settings;
    options.statsPath = stats;
    options.device = device;
    options.validate = validate;
    return runEditor(options);
}

}  // namespace mf::cli
