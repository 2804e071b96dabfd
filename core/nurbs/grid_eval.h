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
#include <cstring>
#include <thread>
#include <vector>

namespace mf {

template <class T>
class SurfaceGridEvaluator {
public:
    // Grid parameters need not be sorted; each must be finite; values outside the domain are
    // clamped to it (as surfacePoint does).
    static Result<SurfaceGridEvaluator> create(const Surface<T>& surface, std::span<const T> us,
                                               std::span<const T> vs) {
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
        e.diagonal_ = controlNetDiagonal(surface);
        e.runsV_ = findRuns(e.tableV_.first);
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
        diagonal_ = controlNetDiagonal(surface_);
        return {};
    }

    // positions[i * numV() + j] = S(us[i], vs[j]); positions must hold numPoints().
    Status positions(std::span<Vec3<T>> positions, int threads = 1) const {
        if (positions.size() < numPoints()) return sizeError(positions.size());
        run(positions.data(), nullptr, threads);
        return {};
    }

    // Also normals[i * numV() + j] = unit normal at (us[i], vs[j]) (surface.h's convention).
    Status positionsNormals(std::span<Vec3<T>> positions, std::span<Vec3<T>> normals, int threads = 1) const {
        if (positions.size() < numPoints() || normals.size() < numPoints())
            return sizeError(std::min(positions.size(), normals.size()));
        run(positions.data(), normals.data(), threads);
        return {};
    }

private:
    Error sizeError(size_t given) const {
        return Error{"output holds " + std::to_string(given) + " points, the grid has " + std::to_string(numPoints())};
    }

    // Per parameter t: the index of its first non-zero basis function, and the values and first
    // derivatives of the degree + 1 non-zero ones, stored by basis index (values[l][t]) so that the
    // inner loop reads them contiguously.
    struct BasisTable {
        std::vector<int> first;
        std::array<std::vector<T>, 4> values, derivs;
    };

    static BasisTable tabulate(const std::vector<T>& knots, int degree, std::span<const T> params) {
        BasisTable table;
        // Padded by a pack so that the evaluation may read whole packs past the last parameter.
        for (auto& v : table.values) v.assign(params.size() + kLanes, T(0));
        for (auto& v : table.derivs) v.assign(params.size() + kLanes, T(0));
        const T start = knots[static_cast<size_t>(degree)], end = knots[knots.size() - static_cast<size_t>(degree) - 1];
        for (size_t t = 0; t < params.size(); ++t) {
            const T u = clampToDomain(params[t], start, end);
            const int span = findSpan<T>(knots, degree, u);
            BasisDerivs<T> ders;
            basisDerivatives<T>(knots, span, u, degree, 1, ders);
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
        Scratch(size_t cols, size_t nv) : row(cols), rowDu(cols), stride(nv + kLanes), out(7 * stride) {}
        std::vector<Vec4<T>> row;    // the row curve R(v) = sum_k N_k(u) P_k(v) at the grid row's u
        std::vector<Vec4<T>> rowDu;  // and its u-derivative
        size_t stride;               // one grid row of results plus a pack of padding
        std::vector<T> out;          // by component: px py pz nx ny nz degenerate
    };

    using RowKernel = void (SurfaceGridEvaluator::*)(int, int, Vec3<T>*, Vec3<T>*, Scratch&) const;

    // Packs of lanes (4 floats or 2 doubles) in GCC/Clang vector extensions: the inner loop works
    // on a pack of grid points at once with the same instructions scalar code would use.
    static constexpr int kLanes = static_cast<int>(16 / sizeof(T));
    typedef T Pack __attribute__((vector_size(16)));

    static Pack load(const T* p) {
        Pack v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    static void store(T* p, const Pack& v) { std::memcpy(p, &v, sizeof v); }

    // One grid row is evaluated run by run of grid columns that share a v-span: within a run the
    // degree + 1 row-curve points are constants and a pack of grid points costs a few multiply-adds
    // over contiguous basis values. Packs may run past a run's end (tables and scratch are padded);
    // the next run overwrites those lanes.
    template <int PU, int PV, bool Normals>
    void evaluateRows(int rowBegin, int rowEnd, Vec3<T>* positions, Vec3<T>* normals, Scratch& scratch) const {
        const int cols = surface_.cols;
        const int nv = numV();
        const size_t stride = scratch.stride;
        Vec4<T>* row = scratch.row.data();
        Vec4<T>* rowDu = scratch.rowDu.data();
        T* px = scratch.out.data();
        T* py = px + stride;
        T* pz = py + stride;
        T* nx = pz + stride;
        T* ny = nx + stride;
        T* nz = ny + stride;
        T* bad = nz + stride;  // non-zero where the normal is degenerate
        const T uRange2 = (surface_.uEnd() - surface_.uStart()) * (surface_.uEnd() - surface_.uStart());
        const T vRange2 = (surface_.vEnd() - surface_.vStart()) * (surface_.vEnd() - surface_.vStart());
        const T diagonal2 = diagonal_ * diagonal_;
        for (int i = rowBegin; i < rowEnd; ++i) {
            const Vec4<T>* net =
                surface_.controlPoints.data() + static_cast<size_t>(tableU_.first[static_cast<size_t>(i)]) * cols;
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
                if constexpr (Normals) rowDu[j] = rd;
            }
            for (const Run& run : runsV_) {
                // R and dR/du at the run's control points, each component broadcast to a pack.
                Pack r[PV + 1][4], ru[PV + 1][4];
                for (int l = 0; l <= PV; ++l)
                    for (int c = 0; c < 4; ++c) {
                        r[l][c] = Pack{} + row[run.first + l][c];
                        if constexpr (Normals) ru[l][c] = Pack{} + rowDu[run.first + l][c];
                    }
                for (int t = run.begin; t < run.end; t += kLanes) {
                    Pack n[PV + 1];
                    for (int l = 0; l <= PV; ++l) n[l] = load(tableV_.values[static_cast<size_t>(l)].data() + t);
                    Pack sx = n[0] * r[0][0], sy = n[0] * r[0][1], sz = n[0] * r[0][2], sw = n[0] * r[0][3];
                    for (int l = 1; l <= PV; ++l) {
                        sx += n[l] * r[l][0], sy += n[l] * r[l][1], sz += n[l] * r[l][2], sw += n[l] * r[l][3];
                    }
                    const Pack invW = T(1) / sw;
                    const Pack x = sx * invW, y = sy * invW, z = sz * invW;
                    store(px + t, x), store(py + t, y), store(pz + t, z);
                    if constexpr (Normals) {
                        // w dS/du and w dS/dv (the common factor 1/w does not change the direction).
                        Pack d[PV + 1];
                        for (int l = 0; l <= PV; ++l) d[l] = load(tableV_.derivs[static_cast<size_t>(l)].data() + t);
                        Pack ax = n[0] * ru[0][0], ay = n[0] * ru[0][1], az = n[0] * ru[0][2], aw = n[0] * ru[0][3];
                        Pack bx = d[0] * r[0][0], by = d[0] * r[0][1], bz = d[0] * r[0][2], bw = d[0] * r[0][3];
                        for (int l = 1; l <= PV; ++l) {
                            ax += n[l] * ru[l][0], ay += n[l] * ru[l][1], az += n[l] * ru[l][2], aw += n[l] * ru[l][3];
                            bx += d[l] * r[l][0], by += d[l] * r[l][1], bz += d[l] * r[l][2], bw += d[l] * r[l][3];
                        }
                        ax -= aw * x, ay -= aw * y, az -= aw * z;
                        bx -= bw * x, by -= bw * y, bz -= bw * z;
                        const Pack cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
                        const Pack length2 = cx * cx + cy * cy + cz * cz;
                        const Pack du2 = ax * ax + ay * ay + az * az, dv2 = bx * bx + by * by + bz * bz;
                        Pack invLength = {}, degenerate = {};
                        const Pack w2 = invW * invW;  // from w dS/du to dS/du, for the absolute test
                        for (int k = 0; k < kLanes; ++k) {
                            invLength[k] = T(1) / std::sqrt(length2[k]);
                            degenerate[k] = normalIsDegenerate(length2[k] * w2[k] * w2[k], du2[k] * w2[k],
                                                               dv2[k] * w2[k], uRange2, vRange2, diagonal2);
                        }
                        store(nx + t, cx * invLength), store(ny + t, cy * invLength), store(nz + t, cz * invLength);
                        store(bad + t, degenerate);
                    }
                }
            }
            Vec3<T>* outP = positions + static_cast<size_t>(i) * nv;
            for (int t = 0; t < nv; ++t) outP[t] = Vec3<T>(px[t], py[t], pz[t]);
            if constexpr (Normals) {
                Vec3<T>* outN = normals + static_cast<size_t>(i) * nv;
                for (int t = 0; t < nv; ++t)
                    outN[t] = bad[t] != T(0)
                                  ? surfaceNormal(surface_, us_[static_cast<size_t>(i)], vs_[static_cast<size_t>(t)])
                                  : Vec3<T>(nx[t], ny[t], nz[t]);
            }
        }
    }

    template <int PU, int PV>
    static RowKernel kernel(bool normals) {
        return normals ? &SurfaceGridEvaluator::evaluateRows<PU, PV, true>
                       : &SurfaceGridEvaluator::evaluateRows<PU, PV, false>;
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

    // Consecutive grid columns [begin, end) whose v-span starts at control column `first`.
    struct Run {
        int begin, end, first;
    };

    static std::vector<Run> findRuns(const std::vector<int>& first) {
        std::vector<Run> runs;
        for (int t = 0; t < static_cast<int>(first.size()); ++t) {
            if (runs.empty() || runs.back().first != first[static_cast<size_t>(t)])
                runs.push_back({t, t + 1, first[static_cast<size_t>(t)]});
            else
                runs.back().end = t + 1;
        }
        return runs;
    }

    Surface<T> surface_;
    std::vector<T> us_, vs_;
    BasisTable tableU_, tableV_;
    std::vector<Run> runsV_;
    T diagonal_ = 0;  // controlNetDiagonal, for the degenerate-normal test
};

}  // namespace mf
