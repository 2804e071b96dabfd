#pragma once
// Reverse computation (the source document's section 5.4): cubic NURBS curves and surfaces that
// pass through given data points, weights 1, clamped knots.
//
// Curve through q_0..q_m: parameters t_0 = 0 < t_1 < ... < t_m = 1 (uniform, chord length or
// centripetal), knots {0,0,0,0, t_1..t_{m-1}, 1,1,1,1}, m + 3 control points P_0..P_{m+2} from the
// m + 1 equations C(t_k) = q_k and two end conditions (The NURBS Book section 9.2), solved as one
// banded system.

#include "core/nurbs/curve.h"
#include "core/nurbs/surface.h"

#include <span>
#include <string_view>
#include <vector>

namespace mf {

enum class Parameterisation { Uniform, ChordLength, Centripetal };

enum class EndCondition {
    Thesis,    // the document's: zero end derivatives, i.e. P_1 = P_0 and P_{n-1} = P_n (flat ends)
    Bessel,    // end derivatives of the parabola through the first (last) three points
    Natural,   // zero second derivatives at the ends
    Tangents,  // given end derivatives C'(0) and C'(1) (with respect to the parameter in [0, 1])
};

struct CurveFitOptions {
    Parameterisation parameterisation = Parameterisation::ChordLength;
    EndCondition end = EndCondition::Bessel;
    glm::dvec3 startDerivative{0.0};  // for EndCondition::Tangents
    glm::dvec3 endDerivative{0.0};
};

struct CurveFit {
    Curve<double> curve;
    std::vector<double> parameters;  // t_k of each data point
    double maxResidual = 0;          // max |C(t_k) - q_k|
};

// Parameters t_0 = 0 .. t_m = 1 for the points. Fails on fewer than 2 points, non-finite values or
// consecutive coincident points (which would give equal parameters).
Result<std::vector<double>> parameterise(std::span<const glm::dvec3> points, Parameterisation method);

Result<CurveFit> interpolateCurve(std::span<const glm::dvec3> points, const CurveFitOptions& options = {});

// Surface through a grid of data points, grid[i][j] with i along u (rows) and j along v
// (columns): every row is interpolated in v, then every column of the resulting control points in
// u (the document's Figure 5.9: rows, then columns), with one knot vector per direction from
// parameters averaged over the rows or columns (The NURBS Book A9.4). A row whose points all
// coincide (a collapsed edge) is allowed and skipped in the averaging. EndCondition::Tangents is
// not available for surfaces.
struct SurfaceFit {
    Surface<double> surface;
    std::vector<double> parametersU, parametersV;
    double maxResidual = 0;
};

Result<SurfaceFit> interpolateSurface(std::span<const std::vector<glm::dvec3>> grid,
                                      const CurveFitOptions& options = {});

// Names used on the command line: uniform|chord|centripetal and thesis|bessel|natural|tangents.
Result<Parameterisation> parseParameterisation(std::string_view name);
Result<EndCondition> parseEndCondition(std::string_view name);

}  // namespace mf
