#include "core/detect/linear_warp.h"

#include <opencv2/core/hal/intrin.hpp>

#include <algorithm>
#include <climits>
#include <cstring>

namespace mf::detect {
namespace {

// OpenCV's fixed point for the mapped position: AB_BITS = 10 fractional bits, of which the top
// INTER_BITS = 5 select the weights (1/32 pixel); round_delta = AB_SCALE / INTER_TAB_SIZE / 2
// rounds the position to the nearest 1/32.
constexpr int kAbBits = 10;
constexpr int kInterBits = 5;
constexpr int kDropBits = kAbBits - kInterBits;
constexpr int kFractionMask = (1 << kInterBits) - 1;
constexpr double kAbScale = 1 << kAbBits;
constexpr int kRoundDelta = 1 << (kDropBits - 1);
constexpr int kBlendBits = 2 * kInterBits;  // of the weights' products
constexpr int kLanes = 8;                   // output pixels per vector step

// OpenCV adds the row and column terms as 32-bit integers (scalar and vector code alike), which
// wrap for a position some 2^21 pixels away; so does this sum, without undefined behaviour.
int wrappingSum(int a, int b) {
    return static_cast<int>(static_cast<unsigned>(a) + static_cast<unsigned>(b));
}

// remapBilinear's value of the taps a b / c d at fraction (fx, fy) in 1/32 pixel. OpenCV's table
// weights are 32 (32 - fx)(32 - fy) and so on (exact in its float products, summing to 2^15) and
// it rounds (sum + 2^14) >> 15; with every weight divided by 32 that is (sum + 2^9) >> 10, the same
// integer. Its one inexact entry, fx = fy = 0, saturates 32768 to 32767 and initInterTab2D's fix of
// the sum gives the lost 1 to d: (32767 a + d + 2^14) >> 15 is still a for any bytes a and d, as
// here. The vector path (RemapVec_8u's 16-bit dot products) sums the same exact products. The taps
// are combined row by row here, which by distributivity is the same integer.
uchar blend(int a, int b, int c, int d, int fx, int fy) {
    const int top = (a << kInterBits) + (b - a) * fx;
    const int bottom = (c << kInterBits) + (d - c) * fx;
    return static_cast<uchar>(((top << kInterBits) + (bottom - top) * fy + (1 << (kBlendBits - 1))) >> kBlendBits);
}

struct Source {
    const uchar* pixels;
    size_t step;
    int lastX, lastY;
};

// The output pixel at source position (px, py) in 1/32 pixel. remapBilinear reads the four taps
// directly where all lie inside and clamps each tap's column and row otherwise (BORDER_REPLICATE),
// which inside changes nothing: the branch is for speed only. OpenCV saturates the integer
// position to 16 bits first; with the image under 32767 pixels a side, a saturated position lies
// outside and clamps to the same edge as the exact one.
uchar sample(const Source& s, int px, int py) {
    const int ix = px >> kInterBits, iy = py >> kInterBits;
    const int fx = px & kFractionMask, fy = py & kFractionMask;
    if (static_cast<unsigned>(ix) < static_cast<unsigned>(s.lastX) &&
        static_cast<unsigned>(iy) < static_cast<unsigned>(s.lastY)) {
        const uchar* const p = s.pixels + static_cast<size_t>(iy) * s.step + static_cast<size_t>(ix);
        return blend(p[0], p[1], p[s.step], p[s.step + 1], fx, fy);
    }
    const size_t x0 = static_cast<size_t>(std::clamp(ix, 0, s.lastX));
    const size_t x1 = static_cast<size_t>(std::clamp(ix + 1, 0, s.lastX));
    const uchar* const row0 = s.pixels + static_cast<size_t>(std::clamp(iy, 0, s.lastY)) * s.step;
    const uchar* const row1 = s.pixels + static_cast<size_t>(std::clamp(iy + 1, 0, s.lastY)) * s.step;
    return blend(row0[x0], row0[x1], row1[x0], row1[x1], fx, fy);
}

// A tap and its right neighbour as one 16-bit lane (the left one in the low byte, little-endian).
ushort tapPair(const uchar* p) {
    ushort pair;
    std::memcpy(&pair, p, sizeof pair);
    return pair;
}

// Whether the four positions (px, py) (1/32 pixel) have all their taps inside (sample's test).
bool allInside(const Source& s, const cv::v_int32x4& px, const cv::v_int32x4& py) {
    const cv::v_int32x4 ix = cv::v_shr<kInterBits>(px), iy = cv::v_shr<kInterBits>(py);
    const cv::v_int32x4 minusOne = cv::v_setall_s32(-1);
    return cv::v_check_all((ix > minusOne) & (ix < cv::v_setall_s32(s.lastX)) & (iy > minusOne) &
                           (iy < cv::v_setall_s32(s.lastY)));
}

// blend for the kLanes positions (px, py) (1/32 pixel; lanes 0-3, then 4-7), whose taps all lie
// inside, into out: the top and bottom sums in 16-bit lanes (at most 32 x 255, so that the
// saturating 16-bit additions never saturate), the last sum as 16-bit dot products.
void blendInside(const Source& s, const cv::v_int32x4 (&px)[2], const cv::v_int32x4 (&py)[2], uchar* out) {
    // A tap's offset x + y * step as a dot product of 16-bit pairs, as in RemapVec_8u (so step < 2^15).
    const cv::v_int16x8 toOffset = cv::v_reinterpret_as_s16(cv::v_setall_s32(static_cast<int>(1 | s.step << 16)));
    const cv::v_int32x4 low16 = cv::v_setall_s32(0xffff);
    int offset[kLanes];
    for (int h = 0; h < 2; ++h) {
        const cv::v_int32x4 xy = (cv::v_shr<kInterBits>(px[h]) & low16) | cv::v_shl<16>(cv::v_shr<kInterBits>(py[h]));
        cv::v_store(offset + 4 * h, cv::v_dotprod(cv::v_reinterpret_as_s16(xy), toOffset));
    }
    const uchar* const p = s.pixels;
    const size_t below = s.step;
    const cv::v_uint16x8 upper(tapPair(p + offset[0]), tapPair(p + offset[1]), tapPair(p + offset[2]),
                               tapPair(p + offset[3]), tapPair(p + offset[4]), tapPair(p + offset[5]),
                               tapPair(p + offset[6]), tapPair(p + offset[7]));
    const cv::v_uint16x8 lower(tapPair(p + offset[0] + below), tapPair(p + offset[1] + below),
                               tapPair(p + offset[2] + below), tapPair(p + offset[3] + below),
                               tapPair(p + offset[4] + below), tapPair(p + offset[5] + below),
                               tapPair(p + offset[6] + below), tapPair(p + offset[7] + below));

    const cv::v_int32x4 fraction = cv::v_setall_s32(kFractionMask);
    const cv::v_int16x8 fx = cv::v_pack(px[0] & fraction, px[1] & fraction);
    const cv::v_int16x8 fy = cv::v_pack(py[0] & fraction, py[1] & fraction);
    const auto across = [&fx](const cv::v_uint16x8& pairs) {  // blend's top or bottom
        const cv::v_int16x8 a = cv::v_reinterpret_as_s16(pairs & cv::v_setall_u16(0xff));
        const cv::v_int16x8 b = cv::v_reinterpret_as_s16(cv::v_shr<8>(pairs));
        return cv::v_shl<kInterBits>(a) + cv::v_mul_wrap(b - a, fx);
    };
    cv::v_int16x8 rows[2], weights[2];
    cv::v_zip(across(upper), across(lower), rows[0], rows[1]);
    cv::v_zip(cv::v_setall_s16(1 << kInterBits) - fy, fy, weights[0], weights[1]);
    const cv::v_int32x4 half = cv::v_setall_s32(1 << (kBlendBits - 1));
    cv::v_pack_u_store(out, cv::v_pack(cv::v_shr<kBlendBits>(cv::v_dotprod(rows[0], weights[0], half)),
                                       cv::v_shr<kBlendBits>(cv::v_dotprod(rows[1], weights[1], half))));
}

// WarpAffineInvoker's position terms of an output row (in 1/1024 pixel): a column's (adelta,
// bdelta) plus the row's, each rounded from double on its own.
struct RowTerms {
    const int* columnX;
    const int* columnY;
    int rowX, rowY;
};

// Output pixel x of a row.
uchar sampleAt(const Source& s, const RowTerms& r, int x) {
    return sample(s, wrappingSum(r.rowX, r.columnX[x]) >> kDropBits, wrappingSum(r.rowY, r.columnY[x]) >> kDropBits);
}

// Output pixels x .. x + kLanes - 1 of a row: together where all their taps lie inside, one by one
// otherwise.
void sampleLanes(const Source& s, const RowTerms& r, int x, uchar* out) {
    const cv::v_int32x4 rowX = cv::v_setall_s32(r.rowX), rowY = cv::v_setall_s32(r.rowY);
    cv::v_int32x4 px[2], py[2];
    for (int h = 0; h < 2; ++h) {  // v_add wraps as wrappingSum
        px[h] = cv::v_shr<kDropBits>(cv::v_load(r.columnX + x + 4 * h) + rowX);
        py[h] = cv::v_shr<kDropBits>(cv::v_load(r.columnY + x + 4 * h) + rowY);
    }
    if (s.step < (1u << 15) && allInside(s, px[0], py[0]) && allInside(s, px[1], py[1])) {
        blendInside(s, px, py, out + x);
        return;
    }
    for (int i = x; i < x + kLanes; ++i) out[i] = sampleAt(s, r, i);
}

}  // namespace

void warpLinear(const cv::Mat& src, cv::Mat& dst, const cv::Matx23d& toSource, cv::Size size) {
    CV_Assert(src.type() == CV_8UC1 && !src.empty() && src.cols < SHRT_MAX && src.rows < SHRT_MAX);
    if (size.empty()) size = src.size();
    cv::Mat source = src;  // holds src's pixels should dst be src and get a new buffer
    dst.create(size, CV_8UC1);
    if (dst.data == source.data) source = source.clone();  // warping in place, as cv::warpAffine

    const cv::Matx23d& m = toSource;
    cv::AutoBuffer<int, 256> columnTerms(2 * static_cast<size_t>(size.width));
    int* const columnX = columnTerms.data();
    int* const columnY = columnX + size.width;
    for (int x = 0; x < size.width; ++x) {
        columnX[x] = cv::saturate_cast<int>(m(0, 0) * x * kAbScale);
        columnY[x] = cv::saturate_cast<int>(m(1, 0) * x * kAbScale);
    }

    const Source s{source.data, source.step, source.cols - 1, source.rows - 1};
    for (int y = 0; y < size.height; ++y) {
        const RowTerms r{columnX, columnY,
                         wrappingSum(cv::saturate_cast<int>((m(0, 1) * y + m(0, 2)) * kAbScale), kRoundDelta),
                         wrappingSum(cv::saturate_cast<int>((m(1, 1) * y + m(1, 2)) * kAbScale), kRoundDelta)};
        uchar* const out = dst.ptr(y);
        if (size.width < kLanes) {
            for (int x = 0; x < size.width; ++x) out[x] = sampleAt(s, r, x);
            continue;
        }
        // The last step overlaps the one before it where the width is no multiple of kLanes.
        for (int x = 0;; x = std::min(x + kLanes, size.width - kLanes)) {
            sampleLanes(s, r, x, out);
            if (x == size.width - kLanes) break;
        }
    }
}

}  // namespace mf::detect
