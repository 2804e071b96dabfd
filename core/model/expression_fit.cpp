#include "core/model/expression_fit.h"

#include "core/model/scan_cavities.h"
#include "core/nurbs/joints.h"

#include "core/util/format.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

// A row's terms over logical unknowns with equal unknowns merged and zeros dropped; rows built
// from stored control points name a logical point once per copy.
void mergeTerms(std::vector<int>& index, std::vector<double>& coef, double dropBelow) {
    std::vector<std::pair<int, double>> terms;
    for (size_t k = 0; k < index.size(); ++k) terms.emplace_back(index[k], coef[k]);
    std::sort(terms.begin(), terms.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    index.clear(), coef.clear();
    for (size_t k = 0; k < terms.size();) {
        double sum = 0;
        const int unknown = terms[k].first;
        for (; k < terms.size() && terms[k].first == unknown; ++k) sum += terms[k].second;
        if (std::abs(sum) > dropBelow) index.push_back(unknown), coef.push_back(sum);
    }
}

// The point of a side at side parameter s, as surface parameters.
void sideParameters(const Surface<double>& s, PatchSideIndex side, double t, double& u, double& v) {
    switch (side) {
        case kBottom:
            u = t, v = s.vStart();
            return;
        case kTop:
            u = t, v = s.vEnd();
            return;
        case kLeft:
            u = s.uStart(), v = t;
            return;
        case kRight:
            u = s.uEnd(), v = t;
            return;
    }
}

}  // namespace

std::vector<SurfaceSeam> surfaceSeams(std::span<const SurfaceBoundary> boundaries) {
    std::vector<SurfaceSeam> seams;
    for (size_t i = 0; i < boundaries.size(); ++i)
        for (size_t j = i + 1; j < boundaries.size(); ++j) {
            const SurfaceBoundary &a = boundaries[i], &b = boundaries[j];
            if (a.curve != b.curve || a.surface == b.surface) continue;
            const double lo = std::max(std::min(a.t0, a.t1), std::min(b.t0, b.t1));
            const double hi = std::min(std::max(a.t0, a.t1), std::max(b.t0, b.t1));
            if (!(hi - lo > 1e-12)) continue;  // touching at a corner only
            auto side = [](const SurfaceBoundary& r, double t) {
                return r.s0 + (t - r.t0) / (r.t1 - r.t0) * (r.s1 - r.s0);
            };
            seams.push_back({a.surface, b.surface, a.side, b.side, side(a, lo), side(a, hi), side(b, lo), side(b, hi)});
        }
    return seams;
}

Result<ExpressionFitter> ExpressionFitter::create(const SurfaceModel& neutral, std::span<const SurfaceSeam> seams,
                                                  const ObjMesh& neutralScan, const ExpressionFitOptions& options) {
    if (Status s = validateSurfaceModel(neutral); !s) return Error{"invalid surface model: " + s.message()};
    for (const SurfaceFeature& f : neutral.features)
        for (const auto& p : f.surface.controlPoints)
            if (p.w != 1.0)
                return Error{"surface " + std::to_string(f.id) + ": only polynomial surfaces (weights 1) are fitted"};
    const int surfaceCount = static_cast<int>(neutral.features.size());
    for (const SurfaceSeam& seam : seams)
        if (seam.a < 0 || seam.b < 0 || seam.a >= surfaceCount || seam.b >= surfaceCount)
            return Error{"a seam names surface " + std::to_string(std::max(seam.a, seam.b)) + ", outside the model"};
    for (const PartingLine& line : options.partingLines)
        if (line.a < 0 || line.b < 0 || line.a >= surfaceCount || line.b >= surfaceCount || line.a == line.b)
            return Error{"parting line " + std::to_string(line.a) + "/" + std::to_string(line.b) +
                         " does not name two surfaces of the model"};

    ExpressionFitter f;
    f.options_ = options;
    f.neutral_ = neutral;
    f.neutralScan_ = neutralScan.vertices;
    f.numberUnknowns();
    if (Status s = f.addDataRows(seams, neutralScan); !s) return s.error();
    f.addBendingRows();
    f.addSeamRows(seams);

    // The normal equations: data + bending + ridge + seam penalty, weights relative to the data.
    const double dataCount = static_cast<double>(f.dataRows_.size());
    f.smoothWeight_ = options.smoothness * dataCount / static_cast<double>(std::max<size_t>(f.smoothRows_.size(), 1));
    f.ridgeWeight_ = options.ridge * dataCount / static_cast<double>(std::max(f.logicalCount_, 1));
    f.seamWeight_ = options.seamPenalty;
    f.jointWeight_ = options.jointWeight * dataCount;
    SymmetricPattern pattern(f.logicalCount_);
    for (const auto* rows : {&f.dataRows_, &f.smoothRows_, &f.seamRows_, &f.jointRows_})
        for (const Row& row : *rows) pattern.couple(row.index);
    f.planned_ = EnvelopeCholesky(pattern);
    auto full = f.assemble(std::vector<char>(static_cast<size_t>(f.logicalCount_), 0));
    if (!full) return full.error();
    f.full_ = std::move(*full);
    return f;
}

bool ExpressionFitter::isPartingLine(int a, int b, bool opening) const {
    return std::any_of(options_.partingLines.begin(), options_.partingLines.end(), [&](const PartingLine& p) {
        return (!opening || p.opens) && ((p.a == a && p.b == b) || (p.a == b && p.b == a));
    });
}

void ExpressionFitter::numberUnknowns() {
    const SharedPoints shared = SharedPoints::find(&neutral_, nullptr);
    logicalCount_ = shared.logicalCount();
    for (const SurfaceFeature& feature : neutral_.features) {
        std::vector<int> logical;
        for (int i = 0; i < feature.surface.rows; ++i)
            for (int j = 0; j < feature.surface.cols; ++j)
                logical.push_back(shared.logicalPoint({ControlPointRef::Kind::Surface, feature.id, i, j}));
        logicalOf_.push_back(std::move(logical));
    }
    // An opening line's points (those on its two surfaces only) get an unknown of their own on the second surface.
    for (const PartingLine& line : options_.partingLines) {
        if (!line.opens) continue;
        for (int l = 0; l < shared.logicalCount(); ++l) {
            bool onA = false, onB = false, elsewhere = false;
            for (const ControlPointRef& c : shared.copies(l)) {
                onA = onA || c.feature == line.a;
                onB = onB || c.feature == line.b;
                elsewhere = elsewhere || (c.feature != line.a && c.feature != line.b);
            }
            if (!onA || !onB || elsewhere) continue;
            const int own = logicalCount_++;
            const int cols = neutral_.features[static_cast<size_t>(line.b)].surface.cols;
            for (const ControlPointRef& c : shared.copies(l))
                if (c.feature == line.b)
                    logicalOf_[static_cast<size_t>(line.b)][static_cast<size_t>(c.row * cols + c.col)] = own;
        }
    }
}

void ExpressionFitter::pointTerms(int s, double u, double v, double sign, Row& row) const {
    const Surface<double>& surface = neutral_.features[static_cast<size_t>(s)].surface;
    BasisDerivs<double> bu, bv;
    const int spanU = findSpan<double>(surface.knotsU, surface.degreeU, u);
    const int spanV = findSpan<double>(surface.knotsV, surface.degreeV, v);
    basisDerivatives<double>(surface.knotsU, spanU, u, surface.degreeU, 0, bu);
    basisDerivatives<double>(surface.knotsV, spanV, v, surface.degreeV, 0, bv);
    for (int a = 0; a <= surface.degreeU; ++a)
        for (int b = 0; b <= surface.degreeV; ++b) {
            const double c = bu[0][a] * bv[0][b];
            if (c == 0) continue;
            const int i = spanU - surface.degreeU + a, j = spanV - surface.degreeV + b;
            row.index.push_back(logicalOf_[static_cast<size_t>(s)][static_cast<size_t>(i * surface.cols + j)]);
            row.coef.push_back(sign * c);
        }
}

Status ExpressionFitter::addDataRows(std::span<const SurfaceSeam> seams, const ObjMesh& neutralScan) {
    // Cavities (nostrils, the lips' slit) are spanned by the face, as in the neutral fit: their
    // vertices get no normal, which keeps them off every surface.
    std::vector<glm::dvec3> normals = vertexNormals(neutralScan);
    const std::vector<char> cavities = cavityVertices(neutralScan, normals);
    for (size_t k = 0; k < normals.size(); ++k)
        if (cavities[k]) normals[k] = glm::dvec3(0);
    feet_ = mapScanToSurfaces(neutral_, neutralScan.vertices, normals, options_.mapping);
    for (const PartingLine& parting : options_.partingLines) {
        OpenLine line{parting.a, parting.b, {}, {}};
        for (const SurfaceSeam& seam : seams) {
            if (isPartingLine(seam.a, seam.b, false)) continue;
            for (const auto& [self, other] : {std::pair{seam.a, seam.b}, std::pair{seam.b, seam.a}}) {
                if (self == line.a) line.besideA.push_back(other);
                if (self == line.b) line.besideB.push_back(other);
            }
        }
        separateAlongOpenLine(feet_, neutral_, neutralScan, normals, line, options_.mapping);
    }
    if (feet_.empty())
        return Error{"no scan vertex lies on the surfaces (within " + formatNumber(options_.mapping.maxDistance) +
                     " cm)"};
    double sum2 = 0;
    for (const ScanFoot& foot : feet_) {
        Row row;
        pointTerms(foot.surface, foot.u, foot.v, 1.0, row);
        mergeTerms(row.index, row.coef, 0.0);
        dataRows_.push_back(std::move(row));
        neutralPoints_.push_back(
            surfacePoint(neutral_.features[static_cast<size_t>(foot.surface)].surface, foot.u, foot.v));
        sum2 += foot.distance * foot.distance;
        neutralMax_ = std::max(neutralMax_, foot.distance);
    }
    neutralRms_ = std::sqrt(sum2 / static_cast<double>(feet_.size()));
    return {};
}

void ExpressionFitter::addBendingRows() {
    for (size_t s = 0; s < neutral_.features.size(); ++s) {
        const Surface<double>& surface = neutral_.features[s].surface;
        auto logical = [&](int r, int c) { return logicalOf_[s][static_cast<size_t>(r * surface.cols + c)]; };
        for (int i = 0; i < surface.rows; ++i)
            for (int j = 0; j < surface.cols; ++j)
                for (int dir = 0; dir < 2; ++dir) {
                    const int di = dir == 0 ? 1 : 0, dj = 1 - di;
                    if (i - di < 0 || j - dj < 0 || i + di >= surface.rows || j + dj >= surface.cols) continue;
                    Row row{{logical(i - di, j - dj), logical(i, j), logical(i + di, j + dj)}, {1.0, -2.0, 1.0}};
                    mergeTerms(row.index, row.coef, 0.0);
                    if (!row.index.empty()) smoothRows_.push_back(std::move(row));
                }
        // C1 across the net's C0 joints, as in the neutral fit (core/nurbs/joints.h).
        forEachC1Row(surface.knotsU, surface.degreeU, surface.knotsV, surface.degreeV, surface.rows, surface.cols,
                     [&](auto a, auto b, auto c, double ca, double cb, double cc) {
                         Row row{{logical(a[0], a[1]), logical(b[0], b[1]), logical(c[0], c[1])}, {ca, cb, cc}};
                         mergeTerms(row.index, row.coef, 1e-13);
                         if (!row.index.empty()) jointRows_.push_back(std::move(row));
                     });
    }
}

void ExpressionFitter::addSeamRows(std::span<const SurfaceSeam> seams) {
    for (const SurfaceSeam& seam : seams) {
        if (isPartingLine(seam.a, seam.b, true)) continue;
        const Surface<double>& sa = neutral_.features[static_cast<size_t>(seam.a)].surface;
        const Surface<double>& sb = neutral_.features[static_cast<size_t>(seam.b)].surface;
        auto toA = [&](double t) { return seam.a0 + (t - seam.b0) / (seam.b1 - seam.b0) * (seam.a1 - seam.a0); };
        auto toB = [&](double t) { return seam.b0 + (t - seam.a0) / (seam.a1 - seam.a0) * (seam.b1 - seam.b0); };
        // The intervals between both sides' knots (in a's side parameter): each side is one cubic on each.
        const double lo = std::min(seam.a0, seam.a1), hi = std::max(seam.a0, seam.a1);
        std::vector<double> breaks = {lo, hi};
        for (double t : seam.sideA == kBottom || seam.sideA == kTop ? sa.knotsU : sa.knotsV)
            if (t > lo && t < hi) breaks.push_back(t);
        for (double t : seam.sideB == kBottom || seam.sideB == kTop ? sb.knotsU : sb.knotsV)
            if (const double ta = toA(t); ta > lo && ta < hi) breaks.push_back(ta);
        std::sort(breaks.begin(), breaks.end());
        for (size_t k = 0; k + 1 < breaks.size(); ++k) {
            if (!(breaks[k + 1] - breaks[k] > 1e-12 * (hi - lo))) continue;
            for (double fraction : {0.1, 0.4, 0.6, 0.9}) {
                const double t = breaks[k] + fraction * (breaks[k + 1] - breaks[k]);
                double ua = 0, va = 0, ub = 0, vb = 0;
                sideParameters(sa, seam.sideA, t, ua, va);
                sideParameters(sb, seam.sideB, toB(t), ub, vb);
                Row row;
                pointTerms(seam.a, ua, va, 1.0, row);
                pointTerms(seam.b, ub, vb, -1.0, row);
                // Both sides' terms on one logical point (shared copies) cancel up to rounding.
                mergeTerms(row.index, row.coef, 1e-13);
                if (!row.index.empty()) seamRows_.push_back(std::move(row));
            }
        }
    }
}

Result<EnvelopeCholesky> ExpressionFitter::assemble(const std::vector<char>& fixed) const {
    EnvelopeCholesky system = planned_;
    std::vector<int> index;
    std::vector<double> coef;
    auto add = [&](const std::vector<Row>& rows, double weight) {
        for (const Row& row : rows) {
            index.clear(), coef.clear();
            for (size_t t = 0; t < row.index.size(); ++t)
                if (!fixed[static_cast<size_t>(row.index[t])])
                    index.push_back(row.index[t]), coef.push_back(row.coef[t]);
            system.addOuterProduct(index, coef, weight);
        }
    };
    add(dataRows_, 1.0);
    add(smoothRows_, smoothWeight_);
    add(seamRows_, seamWeight_);
    add(jointRows_, jointWeight_);
    // A fixed unknown's equation is x = 0 (its right-hand side is zero).
    for (int k = 0; k < logicalCount_; ++k) system.addDiagonal(k, fixed[static_cast<size_t>(k)] ? 1.0 : ridgeWeight_);
    if (Status s = system.factor(); !s) return Error{"the expression fit's system: " + s.message()};
    return system;
}

double ExpressionFitter::seamGap(const std::vector<glm::dvec3>& x) const {
    double gap = 0;
    for (const Row& row : seamRows_) {
        glm::dvec3 sum(0);
        for (size_t t = 0; t < row.index.size(); ++t) sum += row.coef[t] * x[static_cast<size_t>(row.index[t])];
        gap = std::max({gap, std::abs(sum.x), std::abs(sum.y), std::abs(sum.z)});
    }
    return gap;
}

Status ExpressionFitter::solve(const EnvelopeCholesky& system, const std::vector<char>& fixed,
                               std::span<const glm::dvec3> displacements, const std::string& name,
                               std::vector<glm::dvec3>& x, ExpressionFitStats& stats) const {
    const size_t n = static_cast<size_t>(logicalCount_);
    // A^T b of the data rows; the other terms' targets are zero.
    std::vector<glm::dvec3> atb(n, glm::dvec3(0));
    for (size_t k = 0; k < feet_.size(); ++k) {
        const glm::dvec3 target = displacements[static_cast<size_t>(feet_[k].vertex)];
        const Row& row = dataRows_[k];
        for (size_t t = 0; t < row.index.size(); ++t) atb[static_cast<size_t>(row.index[t])] += row.coef[t] * target;
    }
    // Method of multipliers: solve (H + rho C^T C) x = A^T b - C^T mu, then mu += rho C x, until C x ~ 0.
    std::vector<glm::dvec3> work, multipliers(seamRows_.size(), glm::dvec3(0));
    for (int iteration = 0;; ++iteration, ++stats.iterations) {
        x = atb;
        for (size_t r = 0; r < seamRows_.size(); ++r) {
            const Row& row = seamRows_[r];
            for (size_t t = 0; t < row.index.size(); ++t)
                x[static_cast<size_t>(row.index[t])] -= row.coef[t] * multipliers[r];
        }
        for (size_t k = 0; k < n; ++k)
            if (fixed[k]) x[k] = glm::dvec3(0);
        system.solve(x, work);
        double gap = 0;
        for (size_t r = 0; r < seamRows_.size(); ++r) {
            glm::dvec3 residual(0);
            const Row& row = seamRows_[r];
            for (size_t t = 0; t < row.index.size(); ++t)
                residual += row.coef[t] * x[static_cast<size_t>(row.index[t])];
            gap = std::max({gap, std::abs(residual.x), std::abs(residual.y), std::abs(residual.z)});
            multipliers[r] += seamWeight_ * residual;
        }
        if (gap <= options_.seamTolerance) return {};
        if (iteration >= options_.maxSeamIterations)
            return Error{name + ": the seams did not close (gap " + formatNumber(gap) + " cm after " +
                         std::to_string(iteration) + " multiplier updates)"};
    }
}

Result<FittedExpression> ExpressionFitter::fit(const std::string& name,
                                               std::span<const glm::dvec3> displacements) const {
    if (displacements.size() != neutralScanSize())
        return Error{name + ": " + std::to_string(displacements.size()) + " displacements for a scan of " +
                     std::to_string(neutralScanSize()) + " vertices"};
    for (size_t k = 0; k < displacements.size(); ++k)
        if (!std::isfinite(displacements[k].x) || !std::isfinite(displacements[k].y) ||
            !std::isfinite(displacements[k].z))
            return Error{name + ": vertex " + std::to_string(k) + " has a non-finite displacement"};
    const size_t n = static_cast<size_t>(logicalCount_);
    FittedExpression out;
    std::vector<glm::dvec3> x;
    std::vector<char> fixed(n, 0);
    if (Status s = solve(full_, fixed, displacements, name, x, out.stats); !s) return s.error();
    if (options_.zeroBelow > 0) {
        for (size_t k = 0; k < n; ++k) fixed[k] = glm::length(x[k]) < options_.zeroBelow;
        auto reduced = assemble(fixed);
        if (!reduced) return Error{name + ": " + reduced.error().message};
        if (Status s = solve(*reduced, fixed, displacements, name, x, out.stats); !s) return s.error();
    }
    if (options_.decimals > 0) {
        const double scale = std::pow(10.0, options_.decimals);  // exact for up to 22 decimals
        for (glm::dvec3& d : x) d = glm::round(d * scale) / scale;
    }
    for (size_t k = 0; k < n; ++k) {
        if (fixed[k]) x[k] = glm::dvec3(0);  // exactly
        out.stats.movedPoints += x[k] != glm::dvec3(0);
    }
    out.stats.seamGap = seamGap(x);

    out.unit.name = name;
    for (size_t s = 0; s < neutral_.features.size(); ++s) {
        DeltaNet net;
        net.reserve(logicalOf_[s].size());
        for (int l : logicalOf_[s]) net.emplace_back(x[static_cast<size_t>(l)], 0.0);
        out.unit.surfaceDeltas.push_back(std::move(net));
    }

    double sum2 = 0, expressed2 = 0;
    for (size_t k = 0; k < feet_.size(); ++k) {
        glm::dvec3 delta(0);
        const Row& row = dataRows_[k];
        for (size_t t = 0; t < row.index.size(); ++t) delta += row.coef[t] * x[static_cast<size_t>(row.index[t])];
        const size_t vertex = static_cast<size_t>(feet_[k].vertex);
        const double error = glm::distance(delta, displacements[vertex]);
        const double expressed = glm::distance(neutralPoints_[k] + delta, neutralScan_[vertex] + displacements[vertex]);
        sum2 += error * error, expressed2 += expressed * expressed;
        if (error > out.stats.max) out.stats.max = error, out.stats.worstVertex = feet_[k].vertex;
        out.stats.expressedMax = std::max(out.stats.expressedMax, expressed);
    }
    out.stats.vertices = feet_.size();
    out.stats.rms = std::sqrt(sum2 / static_cast<double>(feet_.size()));
    out.stats.expressedRms = std::sqrt(expressed2 / static_cast<double>(feet_.size()));
    return out;
}

}  // namespace mf
