#pragma once
// The generic face's committed inputs, read once per test process: the ICT scan, its landmarks
// and the curve segmentation (assets/, see assets/GENERIC_FACE.md).

#include "core/mesh/obj_mesh.h"
#include "core/model/segmentation.h"

#include <string>
#include <vector>

namespace mf::test {

inline const std::string kAssetsDir = MIMICFACE_ASSETS_DIR;

struct GenericFaceInputs {
    ObjMesh scan;
    std::vector<int> landmarks;
    std::vector<CurveDataPoints> segmentation;
};

const GenericFaceInputs& genericFaceInputs();

}  // namespace mf::test
