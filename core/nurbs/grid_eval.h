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
    // Per parameter t: the index of its first non-zero basis function, and the values and first
    // derivatives of the degree + 1 non-zero ones, stored by basis index (values[l][t]) so that the
    // inner loop reads them contiguously.
    struct BasisTable {
        std::vector<int> first;
        std::array<std::vector<T>, 4> values, derivs;
    };

    static BasisTable tabulate(const std::vector<T>& knots, int degree, std::span<const T> params) {
        BasisTable table;
        for (auto& v : table.values) v.assign(params.size(), T(0));
        for (auto& v : table.derivs) v.assign(params.size(), T(0));
        for (size_t t = 0; t < params.size(); ++t) {
            const int span = findSpan<T>(knots, degree, params[t]);
            BasisDerivs<T> ders;
            basisDerivatives<T>(knots, span, params[t], degree, 1, ders);
            for (int l = 0; l <= degree; ++l) {
                table.values[static_cast<size_t>(l)][t] = ders[0][l];
                table.derivs[static_cast<size_t>(l)][t] = ders[1][l];
            }
            table.first.push_back(span - degree);
        }
        return table;
    }

    // Per-thread working memory, allocated once per call.
    struct Scratch {
        explicit Scratch(size_t cols, size_t nv) : row(cols), rowDu(cols), out(6 * nv), degenerate(nv) {}
        std::vector<Vec4<T>> row;    // the row curve R(v) = sum_k N_k(u) P_k(v) at the grid row's u
        std::vector<Vec4<T>> rowDu;  // and its u-derivative
        std::vector<T> out;          // one grid row of results, by component: px py pz nx ny nz
        std::vector<unsigned char> degenerate;
    };

    using RowKernel = void (SurfaceGridEvaluator::*)(int, int, Vec3<T>*, Vec3<T>*, Scratch&) const;

    // One grid row is evaluated run by run of grid columns that share a v-span: within a run the
    // degree + 1 row-curve points are constants and each grid point is a short chain of
    // multiply-adds over contiguous basis values, which the compiler vectorises across points.
    template <int PU, int PV, bool Normals>
    void evaluateRows(int rowBegin, int rowEnd, Vec3<T>* positions, Vec3<T>* normals, Scratch& scratch) const {
        const int cols = surface_.cols;
        const int nv = numV();
        Vec4<T>* row = scratch.row.data();
        Vec4<T>* rowDu = scratch.rowDu.data();
        T* __restrict__ px = scratch.out.data();
        T* __restrict__ py = px + nv;
        T* __restrict__ pz = py + nv;
        T* __restrict__ nx = pz + nv;
        T* __restrict__ ny = nx + nv;
        T* __restrict__ nz = ny + nv;
        unsigned char* __restrict__ degenerate = scratch.degenerate.data();
        constexpr T tolerance = T(64) * std::numeric_limits<T>::epsilon();  // as normalIsDegenerate
        for (int i = rowBegin; i < rowEnd; ++i) {
            const Vec4<T>* net = surface_.controlPoints.data() + static_cast<size_t>(tableU_.first[static_cast<size_t>(i)]) * cols;
            T nu[PU + 1], du[PU + 1];
            for (int k = 0; k <= PU; ++k) {
                nu[k] = tableU_.values[static_cast<size_t>(k)][static_cast<size_t>(i)];
                du[k] = tableU_.derivs[static_cast<size_t>(k)][static_cast<size_t>(i)];
            }
            for (int j = 0; j < cols; ++j) {
                Vec4<T> r = nu[0] * net[j], rd = du[0] * net[j];
                for (int k = 1; k <= PU; ++k) {
                    r += nu[k] * net[k * cols + j];
                    rd += du[k] * net[k * cols + j];
                }
                row[j] = r;
                rowDu[j] = rd;
            }
            for (int runBegin = 0; runBegin < nv;) {
                const int first = tableV_.first[static_cast<size_t>(runBegin)];
                int runEnd = runBegin + 1;
                while (runEnd < nv && tableV_.first[static_cast<size_t>(runEnd)] == first) ++runEnd;
                T rx[PV + 1], ry[PV + 1], rz[PV + 1], rw[PV + 1];  // R at the run's control points
                T ux[PV + 1], uy[PV + 1], uz[PV + 1], uw[PV + 1];  // dR/du there
                const T* n[PV + 1];
                const T* d[PV + 1];
                for (int l = 0; l <= PV; ++l) {
                    const Vec4<T>& r = row[first + l];
                    const Vec4<T>& rd = rowDu[first + l];
                    rx[l] = r.x, ry[l] = r.y, rz[l] = r.z, rw[l] = r.w;
                    ux[l] = rd.x, uy[l] = rd.y, uz[l] = rd.z, uw[l] = rd.w;
                    n[l] = tableV_.values[static_cast<size_t>(l)].data();
                    d[l] = tableV_.derivs[static_cast<size_t>(l)].data();
                }
                for (int t = runBegin; t < runEnd; ++t) {
                    T sx = 0, sy = 0, sz = 0, sw = 0;
                    for (int l = 0; l <= PV; ++l) {
                        const T b = n[l][t];
                        sx += b * rx[l], sy += b * ry[l], sz += b * rz[l], sw += b * rw[l];
                    }
                    const T invW = T(1) / sw;
                    const T x = sx * invW, y = sy * invW, z = sz * invW;
                    px[t] = x, py[t] = y, pz[t] = z;
                    if constexpr (Normals) {
                        // w dS/du and w dS/dv (the common factor 1/w does not change the direction).
                        T ax = 0, ay = 0, az = 0, aw = 0, bx = 0, by = 0, bz = 0, bw = 0;
                        for (int l = 0; l <= PV; ++l) {
                            const T b = n[l][t], db = d[l][t];
                            ax += b * ux[l], ay += b * uy[l], az += b * uz[l], aw += b * uw[l];
                            bx += db * rx[l], by += db * ry[l], bz += db * rz[l], bw += db * rw[l];
                        }
                        ax -= aw * x, ay -= aw * y, az -= aw * z;
                        bx -= bw * x, by -= bw * y, bz -= bw * z;
                        const T cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
                        const T length2 = cx * cx + cy * cy + cz * cz;
                        const T scale2 = tolerance * tolerance * (ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz);
                        degenerate[t] = !(length2 > scale2);
                        const T invLength = T(1) / std::sqrt(length2);
                        nx[t] = cx * invLength, ny[t] = cy * invLength, nz[t] = cz * invLength;
                    }
                }
                runBegin = runEnd;
            }
            Vec3<T>* outP = positions + static_cast<size_t>(i) * nv;
            for (int t = 0; t < nv; ++t) outP[t] = Vec3<T>(px[t], py[t], pz[t]);
            if constexpr (Normals) {
                Vec3<T>* outN = normals + static_cast<size_t>(i) * nv;
                for (int t = 0; t < nv; ++t)
                    outN[t] = degenerate[t] ? surfaceNormal(surface_, us_[static_cast<size_t>(i)], vs_[static_cast<size_t>(t)])
                                            : Vec3<T>(nx[t], ny[t], nz[t]);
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
            Scratch scratch(static_cast<size_t>(surface_.cols), vs_.size());
            (this->*k)(rows * part / threads, rows * (part + 1) / threads, positions, normals, scratch);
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
