#pragma once
// Moving a document's face through the identity space (core/model/identity_space.h): a change of
// identity weights dw moves every logical point by sum_i dw_i dP_i, the units' delta of one of its
// surface copies (copies of a shared point carry one delta, so seams stay closed). The curve model's
// points that no surface holds (the nose's and the philtrum's centre lines) move by the units'
// displacement at their closest point on the surfaces, so those lines stay on the face.

#include "core/edit/face_document.h"
#include "core/model/expression_set.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace mf {

class IdentityDisplacer {
public:
    // units: identity units whose nets fit the document's surfaces.
    static Result<IdentityDisplacer> create(const FaceDocument& document, const ExpressionSet& units);

    int modes() const { return modes_; }
    // Every logical point's displacement for weight changes dw (one per mode; missing ones are 0).
    std::vector<glm::dvec3> displacements(std::span<const double> dw) const;

private:
    IdentityDisplacer() = default;
    int modes_ = 0;
    std::vector<glm::dvec3> perMode_;  // [logical * modes + mode]
};

}  // namespace mf
