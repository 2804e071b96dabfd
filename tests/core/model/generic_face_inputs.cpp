#include "tests/core/model/generic_face_inputs.h"

#include "core/io/landmarks.h"

#include <catch2/catch.hpp>

namespace mf::test {

const GenericFaceInputs& genericFaceInputs() {
    static const GenericFaceInputs in = [] {
        auto scan = readObj(kAssetsDir + "/third_party/ict-face/neutral_face.obj");
        REQUIRE(scan.ok());
        auto landmarks = readLandmarks(kAssetsDir + "/third_party/ict-face/landmarks.json");
        REQUIRE(landmarks.ok());
        auto seg = readCurveSegmentation(kAssetsDir + "/generic_face_curves.txt", *landmarks,
                                         static_cast<int>(scan->vertices.size()));
        if (!seg) FAIL(seg.error().message);
        return GenericFaceInputs{std::move(*scan), std::move(*landmarks), std::move(*seg)};
    }();
    return in;
}

}  // namespace mf::test
