#pragma once
// Expression units from real data (issue 7): for an expressed scan with the neutral scan's vertex
// order, a delta (dx, dy, dz) per control point of every surface such that the expressed NURBS face
// follows the scan's displacements.
//
// Each mapped scan vertex k (core/model/scan_mapping.h: its closest point (surface, u_k, v_k) on
// the neutral face, the neutral fit's rule) gives one least-squares row: the surface's delta at
// its parameters equals the vertex's displacement, D(u_k, v_k) = q'_k - q_k. The deltas are the
// neutral face's only unknowns, so the neutral fit's residual is neither corrected nor repeated.
// Terms, with the neutral fit's scaling (relative to the number of data rows):
//  - data: sum_k |D(u_k, v_k) - (q'_k - q_k)|^2;
//  - smoothness: second differences of each surface's delta net along rows and columns (a
//    discrete bending energy of the deltas), so regions without data (the eyes, the mouth
//    opening) follow their surroundings smoothly;
//  - a tiny ridge on every delta, so deltas that nothing determines stay zero.
// Watertightness, two mechanisms:
//  - one unknown per logical control point (core/model/shared_points.h): copies of a control point
//    on a shared boundary carry one delta, which keeps collapsed edges collapsed and the halves of
//    a split patch joined;
//  - seam constraints: most neighbours in the generic face share a boundary *curve* but not its
//    control points (each patch refined its sides with its own knots), so equal deltas on
//    coincident points alone would open those seams. Along every seam the two surfaces' boundary
//    deltas must be the same function: both are cubic polynomials on every interval between the
//    union of the two sides' knots, so equality at four points per interval makes them equal
//    everywhere. The equality constraints are solved by the method of multipliers (augmented
//    Lagrangian: a penalty, plus multiplier updates that drive the seam gap to seamTolerance
//    without making the penalty stiff), one factorisation for all expressions.
//
// Polynomial surfaces only (weights 1: a delta on the Cartesian point then moves the surface
// linearly). The matrix depends only on the neutral face and the mapping, so it is factored once
// (core/util/envelope_cholesky.h); each expression costs a few solves, then (zeroBelow) one more
// factorisation with its negligible deltas held at exactly zero, so that a unit only moves the
// region it acts on. Deltas are finally rounded per logical point (decimals), copies alike.

#include "core/model/expression_set.h"
#include "core/model/generic_surfaces.h"
#include "core/model/scan_mapping.h"
#include "core/model/shared_points.h"
#include "core/util/envelope_cholesky.h"

#include <span>
#include <string>
#include <vector>

namespace mf {

// A stretch of boundary two surfaces share: side `sideA` of surface `a` at side parameters s in
// [a0, a1] is side `sideB` of surface `b` at b0 + (s - a0) / (a1 - a0) * (b1 - b0).
struct SurfaceSeam {
    int a = 0, b = 0;
    PatchSideIndex sideA = kBottom, sideB = kBottom;
    double a0 = 0, a1 = 0, b0 = 0, b1 = 0;
};

// The seams of a surface model built from curves: every pair of boundary records on the same
// curve (or split line) of different surfaces whose curve ranges overlap (as sharedEdges()).
std::vector<SurfaceSeam> surfaceSeams(std::span<const SurfaceBoundary> boundaries);

struct PartingLine {
    int a = 0, b = 0;  // surfaces
    bool opens = false;
};

inline const std::vector<PartingLine> kGenericPartingLines = {{sfUpperLip, sfLowerLip, false}};

struct ExpressionFitOptions {
    ScanMappingOptions mapping;
    double smoothness = 0.01;      // bending term weight, relative to the data
    double ridge = 1e-6;           // pull towards zero, relative to the data
    double seamPenalty = 1e4;      // augmented Lagrangian penalty, relative to one data row
    double jointWeight = 1000;     // C1 across the nets' C0 joints, per row, relative to all the data
    double seamTolerance = 1e-13;  // cm: the largest seam gap the solve accepts
    int maxSeamIterations = 200;
    // Deltas below this (cm) in a first solve are fixed at exactly zero and the rest solved again,
    // so that an expression only moves the region it acts on and its file lists only those points.
    double zeroBelow = 1e-3;
    // Deltas are rounded to 10^-decimals cm (0: not rounded), the same for all copies of a point, so
    // that files stay short; the seams then agree to that quantum.
    int decimals = 10;
    // Lines where the scan parts: the generic face's mouth line between sfUpperLip and sfLowerLip
    // (kGenericPartingLines). Vertices near one are mapped to the surface on their side of it along
    // the skin (separateAlongOpenLine). With `opens`, the line's control points also get one delta
    // per surface (points also on a third surface, such as the mouth corners, stay shared) and its
    // seam no constraint, so the lips can part; by default the line stays closed (watertight).
    std::vector<PartingLine> partingLines;
};

struct ExpressionFitStats {
    size_t vertices = 0;
    // |D(u_k, v_k) - (q'_k - q_k)|: how well the deltas reproduce the scan's displacements, cm.
    double rms = 0, max = 0;
    int worstVertex = -1;
    // |S(u_k, v_k) + D(u_k, v_k) - q'_k|: the expressed vertex's distance to the expressed face at
    // its mapped parameters, cm (includes the neutral fit's residual, see ExpressionFitter::neutral*).
    double expressedRms = 0, expressedMax = 0;
    double seamGap = 0;   // the largest |D_a - D_b| at the seam constraints' points, cm (after rounding)
    int iterations = 0;   // multiplier updates until the seams closed (both solves)
    int movedPoints = 0;  // logical control points with a non-zero delta
};

struct FittedExpression {
    ExpressionUnit unit;
    ExpressionFitStats stats;
};

class ExpressionFitter {
public:
    // neutralScan: the scan the neutral face was fitted to (its triangles give the vertex normals and,
    // for open lines, the paths along the skin).
    static Result<ExpressionFitter> create(const SurfaceModel& neutral, std::span<const SurfaceSeam> seams,
                                           const ObjMesh& neutralScan, const ExpressionFitOptions& options = {});

    // displacements[i] = expressed vertex i - neutral vertex i, one per neutral scan vertex.
    Result<FittedExpression> fit(const std::string& name, std::span<const glm::dvec3> displacements) const;

    const std::vector<ScanFoot>& feet() const { return feet_; }
    size_t neutralScanSize() const { return neutralScan_.size(); }
    int logicalCount() const { return logicalCount_; }
    int seamRows() const { return static_cast<int>(seamRows_.size()); }
    // The mapped vertices' distances to the neutral face at their parameters (the neutral fit's residual).
    double neutralRms() const { return neutralRms_; }
    double neutralMax() const { return neutralMax_; }

private:
    // One linear row over logical unknowns: sum_k coef[k] * x[index[k]].
    struct Row {
        std::vector<int> index;
        std::vector<double> coef;
    };

    ExpressionFitter() = default;
    // Construction steps: one unknown per logical control point (plus an opening line's own);
    // the scan's feet and their rows; bending rows; seam constraint rows.
    void numberUnknowns();
    Status addDataRows(std::span<const SurfaceSeam> seams, const ObjMesh& neutralScan);
    void addBendingRows();
    void addSeamRows(std::span<const SurfaceSeam> seams);
    bool isPartingLine(int a, int b, bool opening) const;  // opening: only lines that open
    // The terms of S(u, v) on surface s (times sign): its tensor-product basis over the unknowns.
    void pointTerms(int s, double u, double v, double sign, Row& row) const;
    // The normal equations with the unknowns marked in `fixed` held at zero, factored.
    Result<EnvelopeCholesky> assemble(const std::vector<char>& fixed) const;
    // The method of multipliers on a factored system; x: the deltas per logical point.
    Status solve(const EnvelopeCholesky& system, const std::vector<char>& fixed,
                 std::span<const glm::dvec3> displacements, const std::string& name, std::vector<glm::dvec3>& x,
                 ExpressionFitStats& stats) const;
    double seamGap(const std::vector<glm::dvec3>& x) const;

    ExpressionFitOptions options_;
    SurfaceModel neutral_;
    std::vector<std::vector<int>> logicalOf_;  // per surface, per stored control point (row-major)
    int logicalCount_ = 0;
    std::vector<glm::dvec3> neutralScan_;
    std::vector<ScanFoot> feet_;
    std::vector<glm::dvec3> neutralPoints_;                          // S(u_k, v_k) per foot
    std::vector<Row> dataRows_, smoothRows_, seamRows_, jointRows_;  // dataRows_[k] belongs to feet_[k]
    double smoothWeight_ = 0, ridgeWeight_ = 0, seamWeight_ = 0, jointWeight_ = 0;
    EnvelopeCholesky planned_;  // the ordering and envelope, no values yet
    EnvelopeCholesky full_;     // the factored system with every unknown free
    double neutralRms_ = 0, neutralMax_ = 0;
};

}  // namespace mf
