#pragma once
// What mimicface build-expressions and build-identities share: the generic face's inputs, a set of
// scan shapes (from OBJ files with the scan's vertex order, or a committed displacement file) fitted
// as one unit of control-net deltas per shape (core/model/generic_expressions.h), written, and
// each unit's fit error printed.

#include "core/model/generic_expressions.h"
#include "ui/commands.h"

#include <functional>
#include <string>
#include <vector>

namespace mf::cli {

struct UnitsCommand {
    std::string name;                 // "build-expressions"
    std::string summary;              // the --help text
    std::string shapes;               // "expression shapes"
    std::vector<std::string> shapeComments;  // of a displacement file written from OBJs
    // Fits the units (with the units file's comments), and writes them (atomically).
    std::function<Result<GenericExpressions>(const SurfaceModel& model, const GenericSurfaces& built,
                                             const ObjMesh& scan, const ScanDisplacements& shapes)>
        fit;
    std::function<Status(const std::string& path, const ExpressionSet& set, const SurfaceModel& model)> write;
};

int runBuildUnits(CommandArgs args, const UnitsCommand& command);

}  // namespace mf::cli
