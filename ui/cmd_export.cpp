// mimicface export: a surface model as a triangulated mesh for other tools.

#include "core/io/obj_writer.h"
#include "core/io/zsm.h"
#include "ui/cli/args.h"
#include "ui/commands.h"

#include <cstdio>

namespace mf::cli {

int runExport(CommandArgs args) {
    std::string modelPath, objPath, tess = "32";
    ArgParser parser("export",
                     "Writes a ZSM surface model as a triangulated Wavefront OBJ mesh (positions, normals, one\n"
                     "object per surface, named by its description), evaluated by the CPU reference.");
    parser.positional("MODEL", "a .zsm surface model", &modelPath);
    parser.option("obj", "OUT.obj", "the mesh to write (required)", &objPath);
    parser.option("tess", "N", "points per side of each surface's grid, 2..1024 (default 32)", &tess);
    if (auto exit = parser.parse(args)) return *exit;
    int points = 0;
    try {
        if (objPath.empty()) throw UsageError("--obj OUT.obj is required");
        points = static_cast<int>(parseInteger(tess, "--tess", 2, 1024));
    } catch (const UsageError& e) {
        std::fprintf(stderr, "mimicface export: %s\n\n%s", e.what(), parser.usage().c_str());
        return kExitUsage;
    }
    auto model = readZsm(modelPath);
    if (!model) {
        std::fprintf(stderr, "mimicface export: %s\n", model.error().message.c_str());
        return 1;
    }
    if (Status s = writeObjMesh(objPath, *model, points); !s) {
        std::fprintf(stderr, "mimicface export: %s\n", s.message().c_str());
        return 1;
    }
    std::printf("wrote %s: %zu surfaces, %d x %d points each\n", objPath.c_str(), model->features.size(), points,
                points);
    return 0;
}

}  // namespace mf::cli
