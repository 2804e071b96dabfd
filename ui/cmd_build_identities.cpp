// mimicface build-identities: the generic face's identity units from the ICT Face Model's 100 PCA
// identity modes, deterministically: the committed assets/identities.zid is this command's output.

#include "core/io/identity_file.h"
#include "core/model/generic_identities.h"
#include "ui/build_units.h"

namespace mf::cli {

int runBuildIdentities(CommandArgs args) {
    UnitsCommand command;
    command.name = "build-identities";
    command.summary =
        "Fits the generic face's identity units to the ICT Face Model's 100 identity modes (identityNNN:\n"
        "the shape at weight 1 of PCA mode NNN, weights ~ N(0, 1)), as build-expressions fits expressions:\n"
        "per mode one delta per control point of every surface, written to OUT (an identity file, README).\n"
        "The modes come from the OBJ files of --scan-dir (identity000.obj .. identity099.obj, the scan's\n"
        "vertex order) or from a displacement file (--displacements, e.g.\n"
        "assets/third_party/ict-face/identities_displacements.txt); both give identical bytes. Prints each\n"
        "mode's fit error (cm).";
    command.shapes = "identity modes";
    command.shapeComments = kIdentityShapeComments;
    command.fit = fitGenericIdentities;
    command.write = [](const std::string& path, const ExpressionSet& set, const SurfaceModel& model) {
        return writeIdentities(path, set, model, kIdentityStep);
    };
    return runBuildUnits(args, command);
}

}  // namespace mf::cli
