// mimicface build-expressions: the generic face's expression units from the ICT-FaceKit's shapes,
// deterministically: the committed assets/expressions.zex is this command's output.

#include "core/io/expression_file.h"
#include "ui/build_units.h"

namespace mf::cli {

int runBuildExpressions(CommandArgs args) {
    UnitsCommand command;
    command.name = "build-expressions";
    command.summary =
        "Fits the generic face's expression units to expression shapes of its scan: per shape, one\n"
        "delta per control point of every surface (least squares on the scan's displacements mapped\n"
        "through the neutral fit's parameters, a small smoothness term, shared boundaries kept\n"
        "watertight), written to OUT (an expression file, README). The shapes come from the OBJ files\n"
        "of --scan-dir (the ICT-FaceKit's, same vertex order as the scan) or from a displacement file\n"
        "(--displacements, e.g. assets/third_party/ict-face/expressions_displacements.txt); both give\n"
        "identical bytes. Prints each unit's fit error (cm).";
    command.shapes = "expression shapes";
    command.shapeComments = kExpressionShapeComments;
    command.fit = fitGenericExpressions;
    command.write = writeExpressions;
    return runBuildUnits(args, command);
}

}  // namespace mf::cli
