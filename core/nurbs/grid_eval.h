#pragma once
// Fast evaluation of a NURBS surface on an N x M parameter grid (positions, or positions and unit
// normals), the CPU twin of the GPU's compute evaluator.
//
// Why it is fast: basis values (and first derivatives) are tabulated once per grid row and per
// grid column; for each grid row the four (degree + 1) control rows are first blended into one
// homogeneous "row curve" (and its u-derivative), so each grid point costs only a (degree + 1)-term
// blend in v plus the rational quotient. No heap allocation per point or per row. Degrees 1 to 3
// are compiled with the degree as a constant; the result equals point-by-point evaluation
// (surfacePoint / surfaceNormal) up to rounding, including the degenerate-normal rule.

#include "core/nurbs/surface.h"

#include <algorithm>
#include <array>
#include <thread>
#include <vector>

namespace mf {

template <class T>
class SurfaceGridEvaluator {
public:
    // Grid parameters need not be sorted; each must be finite (values outside the domain clamp).
    static Result<SurfaceGridEvaluator> create(const Surface<T>& surface, std::span<const T> us, std::span<const T> vs) {
        if (Status s = validateSurface(surface); !s) return s.error();
        if (surface.degreeU > 3 || surface.degreeV > 3)
            return Error{"the grid evaluator supports degrees 1 to 3, not " + std::to_string(surface.degreeU) + " x " +
                         std::to_string(surface.degreeV)};
        for (T t : us)
            if (!std::isfinite(t)) return Error{"a u grid parameter is not finite"};
        for (T t : vs)
            if (!std::isfinite(t)) return Error{"a v grid parameter is not finite"};
        SurfaceGridEvaluator e;
        e.surface_ = surface;
        e.us_.assign(us.begin(), us.end());
        e.vs_.assign(vs.begin(), vs.end());
        e.tableU_ = tabulate(surface.knotsU, surface.degreeU, us);
        e.tableV_ = tabulate(surface.knotsV, surface.degreeV, vs);
        return e;
    }

    int numU() const { return static_cast<int>(us_.size()); }
    int numV() const { return static_cast<int>(vs_.size()); }
    size_t numPoints() const { return us_.size() * vs_.size(); }

    // Replaces the control points after an edit that kept degrees, knots and net size; the basis
    // tables stay valid.
    Status setControlPoints(std::span<const Vec4<T>> controlPoints) {
        if (controlPoints.size() != surface_.controlPoints.size())
            return Error{"expected " + std::to_string(surface_.controlPoints.size()) + " control points, got " +
                         std::to_string(controlPoints.size())};
        Surface<T> edited = surface_;
        edited.controlPoints.assign(controlPoints.begin(), controlPoints.end());
        if (Status s = validateSurface(edited); !s) return s;
        surface_ = std::move(edited);
        return {};
    }

    // positions[i * numV() + j] = S(us[i], vs[j]).
    void positions(std::span<Vec3<T>> positions, int threads = 1) const { run(positions.data(), nullptr, threads); }

    // Also normals[i * numV() + j] = unit normal at (us[i], vs[j]) (surface.h's convention).
    void positionsNormals(std::span<Vec3<T>> positions, std::span<Vec3<T>> normals, int threads = 1) const {
        run(positions.data(), normals.data(), threads);
    }

private:
    // Per parameter: index of the first non-zero basis function and the values and first
    // derivatives of the degree + 1 non-zero ones, padded to 4.
    struct BasisTable {
        std::vector<int> first;
        std::vector<std::array<T, 4>> values, derivs;
    };

    static BasisTable tabulate(const std::vector<T>& knots, int degree, std::span<const T> params) {
        BasisTable table;
        for (T t : params) {
            const int span = findSpan<T>(knots, degree, t);
            BasisDerivs<T> ders;
            basisDerivatives<T>(knots, span, t, degree, 1, ders);
            std::array<T, 4> value{}, deriv{};
            for (int j = 0; j <= degree; ++j) {
                value[static_cast<size_t>(j)] = ders[0][j];
                deriv[static_cast<size_t>(j)] = ders[1][j];
            }
            table.first.push_back(span - degree);
            table.values.push_back(value);
            table.derivs.push_back(deriv);
        }
        return table;
    }

    using RowKernel = void (SurfaceGridEvaluator::*)(int, int, Vec3<T>*, Vec3<T>*, Vec4<T>*) const;

    template <int PU, int PV, bool Normals>
    void evaluateRows(int rowBegin, int rowEnd, Vec3<T>* positions, Vec3<T>* normals, Vec4<T>* scratch) const {
        const int cols = surface_.cols;
        const int nv = numV();
        Vec4<T>* row = scratch;           // the row curve R(v) = sum_k N_k(u) P_k(v)
        Vec4<T>* rowDu = scratch + cols;  // and its u-derivative
        for (int i = rowBegin; i < rowEnd; ++i) {
            const Vec4<T>* net = surface_.controlPoints.data() + static_cast<size_t>(tableU_.first[i]) * cols;
            const auto& nu = tableU_.values[static_cast<size_t>(i)];
            const auto& du = tableU_.derivs[static_cast<size_t>(i)];
            for (int j = 0; j < cols; ++j) {
                Vec4<T> r = nu[0] * net[j];
                for (int k = 1; k <= PU; ++k) r += nu[k] * net[k * cols + j];
                row[j] = r;
                if constexpr (Normals) {
                    Vec4<T> rd = du[0] * net[j];
                    for (int k = 1; k <= PU; ++k) rd += du[k] * net[k * cols + j];
                    rowDu[j] = rd;
                }
            }
            Vec3<T>* outP = positions + static_cast<size_t>(i) * nv;
            Vec3<T>* outN = Normals ? normals + static_cast<size_t>(i) * nv : nullptr;
            for (int jj = 0; jj < nv; ++jj) {
                const Vec4<T>* r = row + tableV_.first[static_cast<size_t>(jj)];
                const auto& n = tableV_.values[static_cast<size_t>(jj)];
                Vec4<T> s = n[0] * r[0];
                for (int l = 1; l <= PV; ++l) s += n[l] * r[l];
                const Vec3<T> point = Vec3<T>(s) * (T(1) / s.w);
                outP[jj] = point;
                if constexpr (Normals) {
                    const Vec4<T>* rd = rowDu + tableV_.first[static_cast<size_t>(jj)];
                    const auto& d = tableV_.derivs[static_cast<size_t>(jj)];
                    Vec4<T> su = n[0] * rd[0];
                    Vec4<T> sv = d[0] * r[0];
                    for (int l = 1; l <= PV; ++l) {
                        su += n[l] * rd[l];
                        sv += d[l] * r[l];
                    }
                    // w * dS/du and w * dS/dv: the common factor 1/w does not change the direction.
                    const Vec3<T> tu = Vec3<T>(su) - su.w * point;
                    const Vec3<T> tv = Vec3<T>(sv) - sv.w * point;
                    const Vec3<T> cross = glm::cross(tu, tv);
                    outN[jj] = normalIsDegenerate(cross, tu, tv) ? surfaceNormal(surface_, us_[static_cast<size_t>(i)], vs_[static_cast<size_t>(jj)])
                                                                 : cross * (T(1) / std::sqrt(glm::dot(cross, cross)));
                }
            }
        }
    }

    template <int PU, int PV>
    static RowKernel kernel(bool normals) {
        return normals ? &SurfaceGridEvaluator::evaluateRows<PU, PV, true> : &SurfaceGridEvaluator::evaluateRows<PU, PV, false>;
    }

    template <int PU>
    static RowKernel kernelForV(int pv, bool normals) {
        return pv == 1 ? kernel<PU, 1>(normals) : pv == 2 ? kernel<PU, 2>(normals) : kernel<PU, 3>(normals);
    }

    void run(Vec3<T>* positions, Vec3<T>* normals, int threads) const {
        const int pv = surface_.degreeV;
        const RowKernel k = surface_.degreeU == 1   ? kernelForV<1>(pv, normals)
                            : surface_.degreeU == 2 ? kernelForV<2>(pv, normals)
                                                    : kernelForV<3>(pv, normals);
        const int rows = numU();
        threads = std::clamp(threads, 1, std::max(1, rows));
        auto work = [&](int part) {
            std::vector<Vec4<T>> scratch(2 * static_cast<size_t>(surface_.cols));
            (this->*k)(rows * part / threads, rows * (part + 1) / threads, positions, normals, scratch.data());
        };
        if (threads == 1) {
            work(0);
            return;
        }
        std::vector<std::jthread> pool;
        for (int part = 1; part < threads; ++part) pool.emplace_back(work, part);
        work(0);
    }

    Surface<T> surface_;
    std::vector<T> us_, vs_;
    BasisTable tableU_, tableV_;
};

}  // namespace mf
