#pragma once
// Every tunable of the chapter-4 face detector in one place. Defaults are the source document's
// values where it gives one (thesis.txt, chapter 4); the others are marked "ours" and explained
// in core/detect/README.md.

#include <string>

namespace mf::detect {

struct LuminanceConfig {
    // Off by default (ours): on faces-dev eq. 4.1 turned warm backgrounds into skin, added false
    // positives and found no extra face (README); --normalise-luminance turns it on.
    bool enabled = false;
    double ratioLow = 0.9;   // eq. 4.1: Y / (0.5 (Cb + Cr)) in [0.9, 1] leaves Y unchanged
    double ratioHigh = 1.0;
};

// Eq. 4.2: a pixel is skin when it passes Table 4.1, R > G > B (eq. 4.3) and the YCbCr ranges of
// eq. 3.25.
struct SkinConfig {
    int medianKernel = 3;  // median smoothing before segmentation (section 4.2); odd, 1 = off
    // Table 4.1's band R in [151, 200] prints R-G in [15, 20] then [31, 85], leaving 21..30 (common
    // light skin) uncovered; we read the first range as [15, 30] (set 20 for the literal table).
    int band151FirstRGMax = 30;
    double cbMin = 88.97, cbMax = 130.77;  // eq. 3.25
    double crMin = 124.62, crMax = 176.12;
    double yMin = 32.0, yMax = 234.0;
};

struct RegionConfig {
    // eq. 4.4: t = max(minAreaPixels, minAreaFraction * image area) (fraction and floor: ours).
    double minAreaFraction = 0.0005;
    int minAreaPixels = 80;
    // eq. 4.5: projection bins below separationFraction * (region width or height) are zeroed.
    bool separate = true;
    double separationFraction = 0.15;
    bool fillHoles = true;         // section 4.3: morphological filling
    double maxHoleFraction = 0.08; // ... of holes up to this fraction of the region's box (ours)
    double maxAspect = 2.5;        // eq. 4.6: max(H, W) / min(H, W) < 2.5
};

struct EyeConfig {
    // The candidate's grey image is resampled to this width so that the document's pixel radii
    // (closing 5, closing 3, patch 20) mean the same thing for every face size (ours).
    int canonicalWidth = 100;
    int valleyCloseRadius = 5;     // eq. 4.7: F = close(I, disk 5)
    double valleyFraction = 0.06;  // binarise V keeping this darkest fraction of the upper skin (ours)
    int minValley = 18;            // and never below this grey difference (ours)
    double skipTopFraction = 0.1;  // rule 1's projection ignores the top rows (hairline) (ours)
    int blockCloseRadius = 3;      // closing of the binarised valley image, disk 3
    double upperFraction = 0.6;    // rule 2: eyes lie in the upper part (document: half)
    double minAreaRatio = 0.002;   // rule 2: block area / candidate area (document: [0.01, 0.1])
    double maxAreaRatio = 0.1;
    double peakTolerance = 0.2;    // rule 1: |eye row - projection peak| <= this * height (ours)
    double maxEccentricity = 0.97; // rule 3, eq. 4.8 (the document does not give t)
    double minAreaSimilarity = 0.25;  // rule 3: smaller / larger block area (ours)
    double minDistance = 0.25;     // rule 4: eye distance in [1/4, 1/2] of the face width
    double maxDistance = 0.5;
    // Ours: the eye line of an upright-ish face. 35 finds the tilted heads of the second photo set,
    // for a few more false positives, now that the face cascade's veto removes most (README).
    double maxTiltDegrees = 35.0;
    // Rule 5 (eq. 4.9), comparing one eye with the mirror image of the other (ours): the patch radius
    // (20 px in the document) as a fraction of the face width, and the least correlation.
    double patchRadiusFraction = 0.12;
    double minCorrelation = 0.5;

    // Multi-scale search (ours, README "Scale"): a skin region is often wider than the face in it
    // (faces merged with background or with each other), so rule 4's "face width" is taken as a
    // hypothesis F = region width, /scaleStep, ... down to minFaceWidth, the crop is resampled so
    // that F becomes canonicalWidth, and rules 1-5 are applied to the face box implied by each
    // eye pair (eq. 4.12) instead of to the whole region. Every pair that passes gives a face;
    // overlapping ones are resolved by their correlation (duplicateIoU). Used only for candidates
    // where the document's single hypothesis (the candidate is the face) finds no pair. Off by
    // default: the document's one scale, one pair per candidate.
    bool multiScale = false;  // measured: +1 hit, +7 false positives on faces-dev (README)
    double scaleStep = 1.5;
    int minFaceWidth = 40;           // px of the input image (Haar's minSize is 20)
    int maxCanonicalPixels = 250000; // bounds the cost of a hypothesis far smaller than the region
    double minFaceSkin = 0.55;       // the implied face box must be at least this fraction skin
};

// The eye-pair scan (ours, README "Eye-pair scan"): instead of asking each skin candidate for one
// eye pair (the document's single hypothesis, which fails when faces merge with warm background,
// hair, necks or each other), valley blocks are searched over an image pyramid near skin, and every
// pair is verified in the face frame the pair implies (eqs. 4.10-4.12). Rule 5's correlation only
// enters a pair's score there, it is no gate: at the 37 px faces of group photos the eye patches are
// too small to correlate (README). The document's candidate-by-candidate search runs as well and its
// faces are merged with the scan's; enabled = false gives the document's search only.
struct ScanConfig {
    bool enabled = true;
    // Each pyramid level is scaled so that the face width it looks for becomes canonicalFaceWidth;
    // the document's radii (valley 5, blocks 3, for EyeConfig::canonicalWidth = 100) scale with it.
    int canonicalFaceWidth = 40;
    double minFaceWidth = 30.0;  // px at the working resolution (Haar's minSize is 20)
    // Between levels; rule 4's [1/4, 1/2] band spans a factor 2. Four levels per octave examine each
    // face at about four levels, so whether its pair passes depends less on a pixel of resampling
    // than with fewer levels (README).
    double scaleStep = 1.19;
    // Binarisation of the valley image: at least this fraction darker than the closing (a ratio, so
    // dim and bright faces are treated alike) and at least minValley grey levels (ours).
    double relativeValley = 0.18;
    int minValley = 10;
    // A second binarisation, relative to the neighbourhood (ours): at least localValley times the
    // deepest valley within localWindow face widths. The eyes are among the darkest small features of
    // their face, whatever the light: a dim or shadowed face gives eye blocks here that the 18 % rule
    // misses, and on a contrasted face the eyes come out apart from brows and lids. Blocks of both
    // binarisations are paired (0 = off).
    double localValley = 0.6;
    double localWindow = 1.0;
    // A third binarisation, stricter than the first (ours): at least strictRelativeValley darker than
    // the closing. Its blocks that the first two did not find (an eye cut apart from its brow or lid, a
    // pupil behind a bright lens) add candidate pairs to a face that had none on its eyes, and false
    // pairs with them; a pair using such a block is accepted only when it passes the whole face check
    // and the eye cascade confirms both of its eyes (EyeCheckConfig::strictWindows). 0 = off; used only
    // with the eye check.
    double strictRelativeValley = 0.25;
    double nearSkinFraction = 0.25;  // blocks count only within this x face width of skin pixels
    double minBlockArea = 0.004;     // rule 2's area bounds against the face area canonicalFaceWidth^2
    double maxBlockArea = 0.1;
    // Verification in the eye-normalised face (eye distance eyeDistance px, eyes on one row):
    int eyeDistance = 24;
    double minCheekSkin = 0.6;     // skin fraction of the nose-and-cheeks box under the eyes
    // An eye's grey is the darkest eyeSpotSize x eyeSpotSize box (about an iris) whose centre lies within
    // eyeSpotReach of its block's centre (eye distances).
    double eyeSpotSize = 0.2;
    double eyeSpotReach = 0.1;
    double maxEyeBridgeRatio = 0.9;  // eye grey / mean grey of the nose bridge between them
    double maxEyeCheekRatio = 0.9;   // eye grey / mean grey of the cheek under each eye
    double minBridgeSkin = 0.6;      // skin fraction of the nose bridge between the eyes
    double maxMouthRatio = 0.9;      // darkest row of the mouth band / mean grey of nose and cheeks
    // Faces whose boxes share more than this fraction of the smaller box: the better one is kept
    // (a nostril or mouth-corner "pair" inside a face, a brow pair above the eyes).
    double maxContainment = 0.5;
    // Faces under a face (ranking.h): a face whose eyes both lie between featureDepth and
    // maxFeatureDepth eye distances under another face's eye line, inside its box's width, with an
    // eye distance at most featureScale times the other's, is a part of that face or of its body
    // (nostrils, mouth corners, teeth, chin, necklace, collar) and is dropped. 3.5: a second head
    // cannot sit closer, since eyes-to-chin (1.75, FaceBoxConfig::below) plus eyes-to-crown (about
    // 1.8 eye distances, 11-12 cm against 6.3 cm between the pupils) is about 3.5 eye distances.
    double featureDepth = 0.4;
    double maxFeatureDepth = 3.5;
    double featureScale = 1.2;
    // Parts of a face (ranking.h): a face whose box lies mostly (maxContainment) in a face with an eye
    // distance at least partScale times its own is dropped. The dark pairs inside a face span at most
    // about 0.8 of its eye distance (nostrils 0.4-0.5, the inner rims of spectacles or the inner eye
    // corners 0.6-0.7), so the face's is at least 1.25 times theirs, while two finds of the same pair
    // (at another level or threshold) differ by a few per cent (0 = off).
    double partScale = 1.25;
};

// The face box around the eye pair, eq. 4.12's distances d1..d4 as multiples of the eye distance.
struct FaceBoxConfig {
    double left = 0.65;    // d1
    double right = 0.65;   // d2
    double above = 0.55;   // d3
    double below = 1.75;   // d4
};

// Windows of a Haar cascade around one point of a hypothesis (WindowCascade::windowsAt): sides from
// windowMin to windowMax eye distances in steps of scaleFactor, centres within centreTolerance window
// sides of the point.
struct CascadeWindows {
    double windowMin = 0.35, windowMax = 0.75;
    double scaleFactor = 1.2;
    double centreTolerance = 0.5;
};

// The learned eye check (ours, a deviation from chapter 4; README "Eye check", window_cascade.h):
// OpenCV's Haar eye cascade, evaluated only on windows centred near each eye of a pair.
struct EyeCheckConfig {
    bool enabled = true;
    std::string cascadePath;  // empty: haarcascade_eye.xml from Debian's opencv-data
    // An eye with its lids and corners is about 0.5 eye distances wide.
    CascadeWindows windows;
    // Veto: a pair that passes the face check needs at least vetoWindows accepted windows at one of
    // its eyes.
    int vetoWindows = 1;
    // A pair using a block of the strict binarisation (ScanConfig::strictRelativeValley) must pass the
    // face check and have at least strictWindows accepted windows at each eye.
    int strictWindows = 1;
    // Support (ranking.h): each accepted pair's accepted windows at its weaker eye, counted up to
    // supportWindows (0 = not measured). Of overlapping faces the better-supported one wins before the
    // better-scoring one, and a face inside a larger one is kept when it has the more support: the
    // cascade's eye evidence, not the brightness ratios of the score, decides which of two pairs of one
    // face holds the eyes.
    int supportWindows = 4;
};

// The face cascade (ours; README "Face cascade: route" and "... veto", window_cascade.h): OpenCV's
// frontal-face cascade on windows around the face centre a pair implies, in the frame of its eye line,
// so that a tilted face is upright for it. Route: a pair that the face check and the eye check do not
// accept (too little skin in coloured light or for Table 4.1, contrasts missed narrowly, eyes closed or
// looking down for the eye cascade) is accepted when at least minWindows face windows are, its cheeks
// are at least skinFloor skin and its contrasts pass within slack; its eye support is measured as any
// accepted pair's (0 windows = off). Veto: a pair the checks accept whose eye support is under
// vetoSupport (one eye confirmed only; unmeasured counts as none) needs at least one face window
// (0 = off). Both need the eye check.
struct FaceCascadeConfig {
    std::string cascadePath;  // empty: haarcascade_frontalface_default.xml from Debian's opencv-data
    // The cascade's 24 px window holds a face about 2.8 eye distances wide whose centre is 0.45 eye
    // distances under the eye line (cv::CascadeClassifier's finds on faces-dev's faces, README).
    CascadeWindows windows{.windowMin = 2.2, .windowMax = 3.6, .scaleFactor = 1.1, .centreTolerance = 0.1};
    double centreBelow = 0.45;
    int minWindows = 3;
    double skinFloor = 0.1;
    double slack = 0.1;
    int vetoSupport = 1;
};

// The image-adaptive skin model (ours; skin_model.h): a CbCr Gaussian fitted to the cheeks of the
// faces the eye cascade vouches for (eyeSupport >= minSupport, EyeCheckConfig), and the other faces of
// the photo must have at least minShare of their cheek samples within maxDistance (Mahalanobis; 3.03 =
// the 99 % ellipse of a 2-D Gaussian) of it. Applied with the scan and the eye check.
struct AdaptiveSkinConfig {
    int minSupport = 4;       // windows at the weaker eye (<= EyeCheckConfig::supportWindows): both eyes vouched
    double maxDistance = 3.03;
    double minShare = 0.5;
    double minSpread = 2.0;   // floor of the model's standard deviation (Cb, Cr levels)
    int minSamples = 30;
};

struct DetectorConfig {
    // Images are processed at a long side of at most this many pixels (0 = full size; ours, for
    // speed: the method's cost grows with the pixel count while faces stay findable).
    int workingLongSide = 640;
    LuminanceConfig luminance;
    SkinConfig skin;
    RegionConfig regions;
    EyeConfig eyes;
    FaceBoxConfig box;
    ScanConfig scan;
    EyeCheckConfig eyeCheck;
    FaceCascadeConfig faceCascade;
    AdaptiveSkinConfig adaptiveSkin;
    // Detected boxes overlapping more than this (IoU) with a better one are dropped (ours).
    double duplicateIoU = 0.3;
};

}  // namespace mf::detect
