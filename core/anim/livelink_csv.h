#pragma once
// Live Link Face CSV (Epic Games' iOS face capture app): one row per captured frame,
//   Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut,HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,...
//   00:00:22:17.000,61,0.031,...
// read into a timeline (core/anim/timeline.h) of the ICT expression units.
//
// Timecode is HH:MM:SS:FF.sss, SMPTE-style: FF the frame within the second (0 .. fps - 1), .sss the
// fraction of a frame (Unreal's subframe; optional). Seconds = HH*3600 + MM*60 + SS + (FF + .sss) / fps,
// and the timeline starts at the first row. The frame rate, unless given, is detected from the
// frame field: where it wraps to 0 at a new second, the last frame number + 1; without a wrap
// (a capture under a second), the smallest common rate (24, 25, 30, 48, 50, 60, 120, 240) above
// every frame number seen, flagged as guessed.
// BlendShapeCount is the number of channels after it (61: the 52 ARKit blendshapes and 9 head and
// eye rotations); a mismatch with the header is only a warning.
//
// Channels: the ARKit blendshape columns (first letter in either case) map to the ICT units
// (core/model/arkit_names.h: EyeBlinkLeft -> eyeBlink_L, JawOpen -> jawOpen, BrowInnerUp ->
// browInnerUp_L and browInnerUp_R; ARKit's Left/Right and ICT's _L/_R are both the subject's own
// side). Each driven unit gets a track of linear keys, one per frame where the weight changes
// (runs of equal weights keep only their ends, which evaluates identically), weights clamped to
// [0, 1] with a count of the values clamped. TongueOut has no ICT unit and is skipped; the head
// and eye rotations are read, checked and summarised, not played (the NURBS face has no head or
// eye rig). Other columns are reported as unknown and skipped; ARKit blendshapes without a column
// are reported as missing (their units stay at 0).
//
// Errors (wrong header, non-numeric or non-finite values, ragged rows, bad or backward timecodes,
// absurd sizes) read "FILE:LINE: rule", naming the column where there is one.

#include "core/anim/timeline.h"
#include "core/util/result.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mf {

inline constexpr std::uintmax_t kMaxLiveLinkFileBytes = 128u << 20;  // 128 MiB (~1 hour at 60 fps)
inline constexpr int kMaxLiveLinkFrames = 216000;                    // an hour at 60 fps
inline constexpr int kMaxLiveLinkColumns = 1024;
inline constexpr size_t kMaxLiveLinkLineLength = 64u << 10;  // 64 KiB

struct LiveLinkOptions {
    double frameRate = 0;  // frames per second of the timecodes; 0: detect
};

struct LiveLinkChannel {
    std::string column;       // as in the header
    double min = 0, max = 0;  // raw values, before clamping
    int clamped = 0;          // values outside [0, 1] clamped (blendshapes only)
};

struct LiveLinkCapture {
    Timeline timeline;               // linear tracks per ICT unit; duration = frames' span + one frame
    std::vector<double> frameTimes;  // seconds of every row from the first, increasing
    int frames = 0;
    double frameRate = 0;
    bool frameRateGuessed = false;                 // no wrap of the frame field was seen (see above)
    double startTimecode = 0;                      // seconds of the first row's timecode
    int droppedFrames = 0;                         // frame slots between rows without a row (timecode gaps)
    int clampedValues = 0;                         // all blendshape values clamped to [0, 1]
    std::vector<LiveLinkChannel> blendshapes;      // ARKit blendshape columns, header order
    std::vector<LiveLinkChannel> rotations;        // head and eye rotation columns, header order
    std::vector<std::string> unknownColumns;       // neither: skipped
    std::vector<std::string> missingBlendshapes;   // ARKit blendshapes without a column: zero
    std::vector<std::string> unmappedBlendshapes;  // columns without an ICT unit (TongueOut)
    std::vector<std::string> warnings;             // e.g. a BlendShapeCount that disagrees with the header
};

// The 52 ARKit blendshape names as Live Link Face writes them (EyeBlinkLeft ... TongueOut), and the 9
// rotation columns (HeadYaw ... RightEyeRoll).
std::span<const char* const> liveLinkBlendshapeNames();
std::span<const char* const> liveLinkRotationNames();

Result<LiveLinkCapture> parseLiveLinkCsv(std::string_view text, const std::string& fileName,
                                         const LiveLinkOptions& options = {});
Result<LiveLinkCapture> readLiveLinkCsv(const std::string& path, const LiveLinkOptions& options = {});

// Seconds of a timecode HH:MM:SS:FF[.sss] at fps frames per second; errors say what is wrong.
Result<double> parseLiveLinkTimecode(std::string_view text, double fps);

}  // namespace mf
