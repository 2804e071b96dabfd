#pragma once
// The generic face's identity units (assets/identities.zid): the ICT Face Model's 100 PCA identity
// modes (each the shape at weight 1 of shape = neutral + sum_i w_i (identity_i - neutral), w_i ~
// N(0, 1)), fitted as control-net deltas of the generic face with the expression units' machinery
// (core/model/generic_expressions.h), so that a face of identity weights w is
// P' = P + sum_i w_i dP_i, and expressions add on top: P'' = P' + sum_k e_k dE_k.

#include "core/model/generic_expressions.h"

#include <string>
#include <vector>

namespace mf {

inline constexpr int kIdentityModes = 100;
inline constexpr double kIdentityStep = 1e-4;  // cm: the identity file's quantum (1 um, the scan's step)

// "identity000" .. "identity099": the mode files' and the units' names.
std::string identityName(int mode);

// The comments of the committed files.
extern const std::vector<std::string> kIdentityShapeComments;  // identities_displacements.txt
extern const std::vector<std::string> kIdentityUnitComments;   // identities.zid

// The modes as units, as fitGenericExpressions fits shapes (the same arguments), with the identity
// file's comments; refuses shapes that are not the 100 modes in order.
Result<GenericExpressions> fitGenericIdentities(const SurfaceModel& model, const GenericSurfaces& built,
                                                const ObjMesh& neutralScan, const ScanDisplacements& modes);

}  // namespace mf
