#include "core/model/morph.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace mf {

Result<std::vector<Vec4<double>>> blendMorphs(std::span<const Vec4<double>> base, std::span<const DeltaNet> deltas,
                                              std::span<const double> weights) {
    if (weights.size() != deltas.size())
        return Error{std::to_string(weights.size()) + " weights for " + std::to_string(deltas.size()) +
                     " morph targets"};
    for (size_t k = 0; k < deltas.size(); ++k) {
        if (deltas[k].size() != base.size())
            return Error{"morph target " + std::to_string(k) + " has " + std::to_string(deltas[k].size()) +
                         " deltas for " + std::to_string(base.size()) + " control points"};
        if (!std::isfinite(weights[k])) return Error{"morph weight " + std::to_string(k) + " is not finite"};
    }
    std::vector<Vec4<double>> out;
    out.reserve(base.size());
    for (size_t i = 0; i < base.size(); ++i) {
        glm::dvec4 blended(cartesian(base[i]), base[i].w);
        for (size_t k = 0; k < deltas.size(); ++k) blended += weights[k] * deltas[k][i];
        out.push_back(homogeneous(Vec3<double>(blended), std::max(blended.w, kMinimumBlendedWeight)));
    }
    return out;
}

}  // namespace mf
