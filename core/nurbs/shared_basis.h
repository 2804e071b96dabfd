// Span search and B-spline basis functions with derivatives, written once in the subset of C++
// and GLSL that both compile (docs/ARCHITECTURE.md, convention 1). The CPU evaluator includes it through
// core/nurbs/basis.h, where every function is a template on the scalar; shaders include it with
//   #extension GL_GOOGLE_include_directive : require
//   #define MF_KNOTS_PARAM int knotBase              // how a function receives its knot vector,
//   #define MF_KNOTS_ARG knotBase                    // how it passes it on,
//   #define MF_KNOT(i) knotValues[knotBase + (i)]    // and how it reads knot i
//   #include "core/nurbs/shared_basis.h"
// Optional before inclusion: MF_REAL (GLSL scalar, default float), MF_MAX_ORDER (largest degree + 1,
// default 4 in GLSL, 8 in C++), MF_MAX_DERIV (highest derivative, default 2).
//
// Notation follows The NURBS Book (Piegl & Tiller, 2nd ed.): n + 1 control points, degree p,
// knots U[0 .. n + p + 1], parameter domain [U[p], U[n + 1]].
#ifndef MF_SHARED_BASIS_H
#define MF_SHARED_BASIS_H

// The C++/GLSL dialect switch (kept as written):
// clang-format off

#ifdef __cplusplus
#define MF_FN template <class Real> inline
#define MF_OUT_ARRAY(type, name, n) type (&name)[n]
#define MF_OUT_ARRAY2(type, name, n1, n2) type (&name)[n1][n2]
#define MF_KNOTS_PARAM const Real* knots
#define MF_KNOTS_ARG knots
#define MF_KNOT(i) knots[i]
#ifndef MF_MAX_ORDER
#define MF_MAX_ORDER 8
#endif
#else
#define MF_FN
#define MF_OUT_ARRAY(type, name, n) out type name[n]
#define MF_OUT_ARRAY2(type, name, n1, n2) out type name[n1][n2]
#ifndef MF_REAL
#define MF_REAL float
#endif
#define Real MF_REAL
#ifndef MF_MAX_ORDER
#define MF_MAX_ORDER 4
#endif
#endif

#ifndef MF_MAX_DERIV
#define MF_MAX_DERIV 2
#endif
// clang-format on

// The NURBS Book A2.1, exact at both ends of the range: returns the span s in [p, n] with
// U[s] <= u < U[s + 1]. For u at (or beyond) the end of the domain it returns the last non-empty
// span, so that u == U[n + 1] evaluates the curve's end point; u before the start returns the
// first non-empty span.
// The search is bounded, so corrupt knots or a NaN parameter still end it with an index in range.
MF_FN int mfFindSpan(int n, int p, Real u, MF_KNOTS_PARAM) {
    if (u >= MF_KNOT(n + 1)) {
        int last = n;
        while (last > p && MF_KNOT(last) >= MF_KNOT(n + 1)) --last;
        return last;
    }
    if (u <= MF_KNOT(p)) {
        int first = p;
        while (first < n && MF_KNOT(first + 1) <= MF_KNOT(p)) ++first;
        return first;
    }
    int low = p;
    int high = n + 1;
    int mid = (low + high) / 2;
    for (int iteration = 0; iteration < 64 && (u < MF_KNOT(mid) || u >= MF_KNOT(mid + 1)); ++iteration) {
        if (u < MF_KNOT(mid))
            high = mid;
        else
            low = mid;
        mid = (low + high) / 2;
    }
    return mid;
}

// The span mfFindSpan returns for u in [U[start], U[start + 1]] (a knot interval, both ends
// included), by a short forward scan from `start`: cheaper inside a patch whose interval is known,
// and identical at the shared end of two intervals, whichever patch asks.
MF_FN int mfFindSpanFrom(int n, int start, Real u, MF_KNOTS_PARAM) {
    int span = start;
    while (span < n && MF_KNOT(span + 1) <= u) ++span;
    return span;
}

// The NURBS Book A2.3: the p + 1 non-zero basis functions N[span - p + j], j = 0..p, at u and their
// derivatives up to order nDerivs (<= MF_MAX_DERIV): ders[k][j] = d^k/du^k N[span - p + j](u).
// With nDerivs = 0 it is A2.2 (values only).
MF_FN void mfBasisDerivs(int span, Real u, int p, int nDerivs, MF_KNOTS_PARAM,
                         MF_OUT_ARRAY2(Real, ders, MF_MAX_DERIV + 1, MF_MAX_ORDER)) {
    Real ndu[MF_MAX_ORDER][MF_MAX_ORDER];  // basis values (upper triangle) and knot differences
    Real a[2][MF_MAX_ORDER];
    Real left[MF_MAX_ORDER];
    Real right[MF_MAX_ORDER];
    ndu[0][0] = Real(1);
    for (int j = 1; j <= p; ++j) {
        left[j] = u - MF_KNOT(span + 1 - j);
        right[j] = MF_KNOT(span + j) - u;
        Real saved = Real(0);
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            Real temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
    for (int j = 0; j < MF_MAX_ORDER; ++j) {  // every entry is written before it is read; this
        a[0][j] = Real(0);                    // only spares compilers the doubt
        a[1][j] = Real(0);
    }
    for (int r = 0; r <= p; ++r) {
        int s1 = 0;
        int s2 = 1;
        a[0][0] = Real(1);
        for (int k = 1; k <= nDerivs; ++k) {
            Real d = Real(0);
            int rk = r - k;
            int pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            int j1 = rk >= -1 ? 1 : -rk;
            int j2 = r - 1 <= pk ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[k][r] = d;
            int swap = s1;
            s1 = s2;
            s2 = swap;
        }
    }
    Real factor = Real(p);
    for (int k = 1; k <= nDerivs; ++k) {
        for (int j = 0; j <= p; ++j) ders[k][j] *= factor;
        factor *= Real(p - k);
    }
}

// The cubic case every face surface uses: the four basis functions of span at u and their first
// derivatives (what the tessellation and compute shaders need per vertex).
MF_FN void mfCubicBasis(int span, Real u, MF_KNOTS_PARAM, MF_OUT_ARRAY(Real, values, 4),
                        MF_OUT_ARRAY(Real, firstDerivs, 4)) {
    Real ders[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    mfBasisDerivs(span, u, 3, 1, MF_KNOTS_ARG, ders);
    for (int j = 0; j < 4; ++j) {
        values[j] = ders[0][j];
        firstDerivs[j] = ders[1][j];
    }
}

#endif  // MF_SHARED_BASIS_H
