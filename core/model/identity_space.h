#pragma once
// The face's identity space: the generic face moved by identity units whose weights are N(0, 1)
// (core/model/generic_identities.h). The shape sliders, random faces and the plausibility readout
// work in it. A face of weights w has the control points P(w) = P0 + sum_i w_i dP_i; its landmarks
// stay at their (surface, u, v) (core/model/surface_landmarks.h), so on the generic face's
// polynomial surfaces (weights 1) they move linearly with w.

#include "core/model/expression_set.h"
#include "core/model/proportions.h"
#include "core/model/surface_landmarks.h"

#include <random>
#include <span>
#include <vector>

namespace mf {

class IdentitySpace {
public:
    // units: one per mode, nets fitting `generic`; landmarks on `generic`.
    static Result<IdentitySpace> create(const SurfaceModel& generic, const ExpressionSet& units,
                                        std::vector<SurfacePoint> landmarks);

    int modes() const { return static_cast<int>(units_.units.size()); }
    const SurfaceModel& generic() const { return generic_; }
    const ExpressionSet& units() const { return units_; }
    const std::vector<SurfacePoint>& landmarkPoints() const { return landmarks_; }

    // The face of weights w (one per mode; missing ones are 0).
    SurfaceModel face(std::span<const double> w) const;
    // The landmarks of the face of weights w, and d landmark / d w_mode (one per landmark).
    std::vector<glm::dvec3> landmarks(std::span<const double> w) const;
    std::span<const glm::dvec3> landmarkDerivatives(int mode) const { return landmarkDerivatives_[static_cast<size_t>(mode)]; }

    // The weights of the face in the space nearest `face` (least squares over every stored control
    // point: Cartesian positions, a face with the generic face's nets), what is left outside it, and
    // how unlikely the weights are: the Mahalanobis distance |w| under the N(0, I) prior.
    struct Projection {
        std::vector<double> weights;
        double residualRms = 0, residualMax = 0;  // cm, over the control points
        double mahalanobis = 0;
    };
    Result<Projection> project(const SurfaceModel& face) const;

    // The weights that change `target` by deltaCm at the least prior cost, the smallest change
    // |w' - w|, while the measurements `held` stay as they are (none: the others follow the target as
    // the space correlates them; a wider nose then comes with a wider face). The measurements are not
    // linear in w: Newton steps of the minimum-norm solution of the linearised constraints, until
    // every one is within 1e-6 cm. `landmarks` are the face's at weights w (landmarks(w), or those of
    // a face the space holds up to free edits: the units move them alike). Refuses a change the units
    // cannot make.
    Result<std::vector<double>> changeMeasurement(std::span<const glm::dvec3> landmarks, std::span<const double> w,
                                                  const Measurement& target, double deltaCm,
                                                  std::span<const Measurement> held = {}) const;

private:
    IdentitySpace() = default;

    SurfaceModel generic_;
    ExpressionSet units_;
    std::vector<SurfacePoint> landmarks_;
    std::vector<glm::dvec3> genericLandmarks_;
    std::vector<std::vector<glm::dvec3>> landmarkDerivatives_;  // [mode][landmark]
    std::vector<double> gramFactor_;  // Cholesky factor of the units' Gram matrix, modes x modes, lower
};

// Identity weights drawn from N(0, sigma^2), one per mode, the same for the same seed: Box-Muller on
// std::mt19937_64, whose output the C++ standard fixes (std::normal_distribution's is not).
std::vector<double> randomIdentityWeights(unsigned long long seed, double sigma, int modes);

// The threshold past which a face's weights are implausible: |w| of a face drawn from the prior
// exceeds it with probability 0.001 (the chi distribution with `modes` degrees of freedom).
double implausibleMahalanobis(int modes);

}  // namespace mf
