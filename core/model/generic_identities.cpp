#include "core/model/generic_identities.h"

#include <cstdio>

namespace mf {

std::string identityName(int mode) {
    char name[16];
    std::snprintf(name, sizeof name, "identity%03d", mode);
    return name;
}

const std::vector<std::string> kIdentityShapeComments = {
    "ICT Face Model identity modes (ICT Face Model Light, MIT License, Copyright (c) 2020 USC Institute for",
    "Creative Technologies; see LICENSE beside this file): identityNNN is the shape at weight 1 of mode NNN,",
    "as displacements of neutral_face.obj's vertices, written by mimicface build-identities --write-displacements",
    "from the 100 identity OBJ files. v VERTEX DX DY DZ: in steps of 1e-4 cm, covered vertices only (r ranges).",
};

const std::vector<std::string> kIdentityUnitComments = {
    "MimicFace identity units: the ICT Face Model's 100 PCA identity modes (MIT License, USC ICT) as control-net",
    "deltas of the generic face (assets/generic_face.zsm) at weight 1 (weights ~ N(0, 1)), written by mimicface",
    "build-identities. s SURFACE N...: the whole net's DX DY DZ in steps of 1e-4 cm; deltas under 1e-3 cm are zero.",
};

Result<GenericExpressions> fitGenericIdentities(const SurfaceModel& model, const GenericSurfaces& built,
                                                const ObjMesh& neutralScan, const ScanDisplacements& modes) {
    if (modes.shapes.size() != static_cast<size_t>(kIdentityModes))
        return Error{"the identity modes are " + std::to_string(kIdentityModes) + " shapes, not " +
                     std::to_string(modes.shapes.size())};
    for (int k = 0; k < kIdentityModes; ++k)
        if (modes.shapes[static_cast<size_t>(k)].name != identityName(k))
            return Error{"identity mode " + std::to_string(k) + " is named '" +
                         modes.shapes[static_cast<size_t>(k)].name + "', not '" + identityName(k) + "'"};
    auto fitted = fitGenericExpressions(model, built, neutralScan, modes);
    if (!fitted) return fitted.error();
    fitted->set.comments = kIdentityUnitComments;
    return fitted;
}

}  // namespace mf
