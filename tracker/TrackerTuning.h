#pragma once
// TrackerTuning: every tuning number of hd::Tracker's rooms, named, with its unit in the name.
// Plain data with in-class defaults (the values the tracker was measured with, tracker/TRACKER.md);
// the settings a user may change are in TrackerSettings, these are the tracker's own.
//
// Units in the names: Px = frame pixels; Cells = cells of a sampling grid (a search window's grid,
// or the reduced frame the acquisition scans, `reducedFrameWidthCells` wide); R1 = the hand's
// radius; FaceR = the face's radius; R2 = a support ring's radius; Deg = degrees; Frames = nominal
// frames of 1 / nominalFrameRateHz seconds (1/30 s), counted from the frames' timestamps
// (FrameClock): at 30 fps one per frame, at 15 fps two per frame, a dropped frame counts too.
// A bare fraction (a weight, a gain, a blend) has no unit. Velocities are pixels per nominal
// frame; per-frame dampings act once per nominal frame. Counts of samples (the calibration
// frames) and of votes (TrackerSettings::shapeHysteresisFrames) count tracked frames.
// A blend written as `old * keep + new * gain` keeps both numbers: 1 - gain is not always the
// float `keep` (0.85f != 1 - 0.15f), and the figures are kept to the digit.

#include <cstddef>

namespace hd {

struct TrackerTuning {
    // ---- Time (FrameClock) ------------------------------------------------------------------
    /// The frame rate the counts in frames and the per-frame gains were measured at, frames per
    /// second.
    double nominalFrameRateHz = 30.0;

    // ---- Search windows (SearchWindow) ------------------------------------------------------
    /// Smallest half-side of a search window, pixels.
    float minWindowHalfPx = 2.0f;
    /// Side of the square opening that removes isolated skin cells, cells.
    int skinOpeningCells = 3;
    /// Luminance edge strength (mean of |Sobel x| and |Sobel y|, grey levels) that counts as an
    /// edge next to skin.
    int lumaEdgeMin = 40;
    /// Side of the dilation of the skin cells within which luminance edges count, cells.
    int lumaEdgeNearSkinCells = 3;

    // ---- Part measurement, Eq. 1-3 (PartMeasurement) ----------------------------------------
    /// Smallest part radius that is measured at all, pixels.
    float minPartRadiusPx = 0.5f;
    /// How far out a hand's shape mask reaches, R1: finger tips are about two palm radii out.
    float shapeMaskReachR1 = 2.1f;
    /// Margin added to the measured disk when gathering cells, in the part's radius: the centre
    /// moves less than half a radius per iteration.
    float measureReachMarginR = 0.5f;
    /// Largest step of the centre per iteration, in the part's radius.
    float maxStepR = 0.5f;
    /// A competitor farther than this many times (maxD x its radius) from the window cannot win
    /// a cell of it and is left out.
    float competitorCullScale = 2.2f;
    /// Skin fraction of the part's disk above which the part lies inside a larger skin region.
    float allSkinFill = 0.92f;
    /// Scale of the colour weight wc inside a larger skin region (the colour centroid then only
    /// repeats the disk's centre; the edges are trusted instead).
    float allSkinColorScale = 0.2f;
    /// Fewest own skin cells (and colour-centroid cells) of a valid measurement.
    int minSkinCells = 3;
    /// Step below which the iterations have converged, cells.
    float convergedStepCells = 0.05f;
    /// Smallest inscribed palm disk that gives a palm prior, radius in cells.
    double minPalmRadiusCells = 1.5;
    /// Cells whose distance-transform value is at least this fraction of the peak form the peak.
    float palmPeakFraction = 0.85f;

    // ---- Face: roll from the eye line (FaceTracker) -----------------------------------------
    /// Band of the face, in face coordinates (v down, upright), that holds the eyes: from
    /// eyeBandTopFaceR above the centre to eyeBandBottomFaceR below it.
    float eyeBandTopFaceR = 0.45f;
    float eyeBandBottomFaceR = 0.02f;
    /// Horizontal distance of eye cells from the face's axis, face radii.
    float eyeMinOffsetFaceR = 0.12f;
    float eyeMaxOffsetFaceR = 0.68f;
    /// Fewest cells of each eye cluster.
    int minEyeCells = 2;
    /// Largest ratio of the two clusters' masses (a hand or hair over one eye would tilt the line).
    double maxEyeClusterRatio = 2.5;
    /// Smallest distance between the two clusters' centroids, face radii.
    float minEyeSpacingFaceR = 0.3f;

    // ---- Face: acquisition (FaceAcquisition) ------------------------------------------------
    /// Width of the reduced frame the face fallback, the background sample and the hand
    /// acquisition scan, cells.
    int reducedFrameWidthCells = 96;
    /// Fewest rows of that reduced frame, cells.
    int reducedFrameMinHeightCells = 8;
    /// Background sample without a face: the top band is 1/bgTopBandDivisor of the height, each
    /// side band 1/bgSideBandDivisor of the width and bgSideBandHeightTenths/10 of the height
    /// (integer cells), at least bgMinBandCells.
    int bgTopBandDivisor = 8;
    int bgSideBandDivisor = 7;
    int bgSideBandHeightTenths = 6;
    int bgMinBandCells = 2;
    /// Background sample with a face: the ellipse left out over the face, half-axes in face
    /// rectangle sides (plus one cell).
    float bgFaceMaskScale = 0.9f;
    /// The neck left out below the face: from bgNeckLeft to bgNeckRight of the face rectangle's
    /// width, down to bgNeckBottom of its height below its top.
    float bgNeckLeft = 0.1f;
    float bgNeckRight = 0.9f;
    float bgNeckBottom = 2.2f;
    /// Disk left out around each tracked hand, R1 (plus one cell).
    float bgHandMaskR1 = 2.5f;
    /// The skin fallback thresholds the skin probability at this multiple of the skin threshold.
    int faceSkinThresholdScale = 2;
    /// Skin blobs the fallback accepts as a face: area at least 1/minFaceBlobAreaDivisor and at
    /// most 1/maxFaceBlobAreaDivisor of the reduced frame, at least minFaceBlobWidthCells wide,
    /// at most 1/maxFaceBlobWidthDivisor of the frame wide and maxFaceBlobHeightThirds/3 of it high.
    int minFaceBlobAreaDivisor = 200;
    int maxFaceBlobAreaDivisor = 6;
    int minFaceBlobWidthCells = 4;
    int maxFaceBlobWidthDivisor = 2;
    int maxFaceBlobHeightThirds = 2;
    /// The face's width is measured over the top 1/faceTopRowsDivisor of the frame's rows of the
    /// blob; narrower than minFaceTopWidthCells is no face.
    int faceTopRowsDivisor = 4;
    int minFaceTopWidthCells = 3;
    /// The skin fallback's candidates (faceCandidatesFromSkin), topmost first: at most this many
    /// are verified per attempt.
    int maxFaceCandidates = 4;
    /// Verification of a candidate by the Haar cascade (FaceDetector::verify): the candidate,
    /// padded by verifyPaddingSides of its size on each side, is scaled so that its width is
    /// verifyFaceWidthPx, then verifyScaleStep times that, verifyScales scales in all (a 25 px
    /// face in the detector's 160-pixel reduction gets 2-4 raw hits, at 40-64 px a dozen; which
    /// scale answers varies from face to face), with verifyMinNeighbours overlapping hits; the
    /// face found must be at least verifyMinWidthShare of the candidate's width.
    int verifyFaceWidthPx = 40;
    double verifyScaleStep = 1.25;
    int verifyScales = 3;
    float verifyPaddingSides = 0.5f;
    int verifyMinNeighbours = 2;
    float verifyMinWidthShare = 0.6f;
    /// A verified blob keeps its own rectangle when the cascade's face is at least
    /// verifyKeepBlobWidthShare of its width and centred within verifyKeepBlobOffsetShare of its
    /// width of its centre; otherwise (a blob merged with a patch beside the face) the cascade's
    /// rectangle is the face.
    float verifyKeepBlobWidthShare = 0.75f;
    float verifyKeepBlobOffsetShare = 0.2f;
    /// Verification by the eyes (hasEyeFeatures), where no cascade confirms: the candidate on a
    /// grid eyeCheckGridCells wide; cells darker than eyeCheckDarkFraction of its median are dark;
    /// a row above eyeCheckBandBottom of its height (from the top) crosses the eyes when it has a
    /// dark cell on each side between eyeCheckSideOuter and eyeCheckSideInner of the width from
    /// that side, and none in the middle between them; at least eyeCheckMinRows such rows.
    int eyeCheckGridCells = 24;
    float eyeCheckDarkFraction = 0.75f;
    float eyeCheckBandBottom = 0.6f;
    float eyeCheckSideOuter = 0.1f;
    float eyeCheckSideInner = 0.42f;
    int eyeCheckMinRows = 2;
    /// Height of the fallback's face rectangle, in its width.
    double faceHeightPerWidth = 2.6;
    /// Smallest face rectangle side accepted, pixels.
    int minFaceSidePx = 6;
    /// The fallback's rectangle includes the forehead's hair line: its skin sample starts
    /// 1/fallbackSkinOffsetDivisor of its height lower.
    int fallbackSkinOffsetDivisor = 10;
    /// Face radius from the rectangle: 0.5 sqrt(width x width x haarRadiusAspect) for a Haar
    /// detection, 0.5 sqrt(width x height x fallbackRadiusAspect) for the skin fallback.
    double haarRadiusAspect = 1.25;
    double fallbackRadiusAspect = 0.8;
    /// The fallback's face centre lies at this fraction of its rectangle's half-height.
    float fallbackCentreHalfHeights = 0.85f;
    /// Smallest face radius a track starts with, pixels.
    float minFaceRadiusPx = 4.0f;
    /// Face-tracking passes that settle a new face on its blob before the hands are searched.
    int faceSettlePasses = 3;
    /// Confidence of a part just started.
    float startConfidence = 0.5f;

    // ---- Static background (StaticBackground) ------------------------------------------------
    /// Width of the grid the static background is learnt on, cells (its height keeps the
    /// frame's aspect): the cost does not grow with the frame.
    int staticGridCells = 64;
    /// Nominal frames between two samples of the grid.
    int staticUpdateFrames = 4;
    /// A cell is still while 0.5 |dY| + |dCr| + |dCb| from its running mean is at most this,
    /// grey levels; the mean then moves by 1 - staticMeanKeep towards the sample.
    float staticMaxChangeLevels = 12.0f;
    float staticMeanKeep = 0.75f;
    /// Nominal frames a cell must stay still to be static (a person's hands do not rest that
    /// long on the synthetic sets' tuning clips; a wall does).
    int staticStillFrames = 90;
    /// A tracked hand with at least this share of its disk (R1) on static cells for more than
    /// staticSuspectFrames nominal frames lies on the background: it is dropped and searched for
    /// again, with the static cells left out.
    float staticHandShare = 0.8f;
    int staticSuspectFrames = 30;
    /// ... and only when at least staticRingSkinShare of the ring from staticRingInnerR1 to
    /// staticRingOuterR1 around it is static skin (a hand at rest has its sleeve, forearm and
    /// the room around it; a wall's patch surrounds what lies on it).
    float staticRingInnerR1 = 1.3f;
    float staticRingOuterR1 = 2.5f;
    float staticRingSkinShare = 0.6f;
    /// Body geometry: a hand candidate farther from the face's centre than this many face radii
    /// is out of the person's reach (measured on the truth: at most 7.6 on every tuning set).
    float maxHandReachFaceR = 9.0f;

    // ---- Face: tracking (FaceTracker) -------------------------------------------------------
    /// A hand closer to the face's prediction than face radius + this many R1 is in front of it.
    float handOverFaceR1 = 0.6f;
    /// Measured disk of the face (Eq. 1-3, maxD), face radii.
    float faceMeasureFaceR = 1.25f;
    /// Eq. 3 weights of the face (colour only).
    float faceColorWeight = 1.0f;
    float faceEdgeWeight = 0.0f;
    /// Mean-shift iterations of the face while acquiring / per frame.
    int faceAcquireIterations = 6;
    int faceTrackIterations = 3;
    /// Smallest own skin area of a seen face, in face-disk areas (pi R^2).
    float minFaceAreaDisks = 0.3f;
    /// Velocity kept per frame while the face is not seen.
    float faceMissVelocityKeep = 0.5f;
    /// Confidences: face not seen (occluded), face held still behind a hand.
    float faceOccludedConfidence = 0.2f;
    float faceHandOverConfidence = 0.4f;
    /// Velocity update: vel = vel x faceVelocityKeep + (pos - prev) x faceVelocityGain x
    /// faceVelocityScale, pixels per frame.
    float faceVelocityKeep = 0.5f;
    float faceVelocityGain = 0.5f;
    float faceVelocityScale = 0.5f;
    /// Smallest equivalent radius from the moments that updates the face radius, pixels.
    float minFaceRadiusMeasurePx = 2.0f;
    /// Face radius smoothing: r x keep + measured x gain.
    float faceRadiusKeep = 0.85f;
    float faceRadiusGain = 0.15f;
    /// Face radius bounds: in the radius that started the track (a lean changes the size by about
    /// 1.3 at most), and at most this fraction of the frame's smaller side.
    float faceRadiusMinStart = 0.6f;
    float faceRadiusMaxStart = 1.6f;
    /// The upper bound when the track started from a Haar detection, whose rectangle is the
    /// face's own size (a blob's may be half a face): skin of a wall right beside the face must
    /// not grow it (it then hid the hands below it from the acquisition).
    float faceRadiusMaxCascade = 1.0f;
    /// Such a face (started from the cascade, its blob merged with the background) is looked at
    /// again by the cascade every faceReverifyFrames nominal frames, on a square of
    /// faceReverifySideFaceR face radii (the width of the Haar rectangle the radius came from:
    /// 2 / sqrt(haarRadiusAspect)); the centre goes to the face found.
    int faceReverifyFrames = 15;
    float faceReverifySideFaceR = 1.79f;
    /// When the upright look finds none, the square is looked at turned by +faceReverifyTurnDeg,
    /// then by -faceReverifyTurnDeg, degrees: a head rolled past the frontal cascade's reach (about
    /// 15 degrees) is found again, and its centre with it.
    double faceReverifyTurnDeg = 20.0;
    /// Between two looks, such a face's centre stays within faceLeashFaceR face radii of where the
    /// cascade last saw it (the patch beside it pulls the colour centroid sideways every frame).
    float faceLeashFaceR = 0.3f;
    float faceRadiusMaxFrameSide = 0.25f;
    /// An eye-line or blob-axis roll farther than this from the last roll is refused, degrees.
    float maxRollJumpDeg = 40.0f;
    /// Blob elongation (major / minor axis) above which its axis gives the roll.
    float minRollElongation = 1.08f;
    /// The blob's axis gives no roll beyond this many degrees from upright (the truth's rolls on
    /// every tuning set lie within -35..25 degrees; a face merged with a wall's patch beside it
    /// lies on its side, +-80..90).
    float maxAxisRollDeg = 50.0f;
    /// Roll smoothing: roll += gain x (measured - roll).
    float rollGain = 0.6f;
    /// Tracked frames (samples, not nominal frames) that calibrate a part's radius
    /// (z = R1 / calibrated R1): 1/3 s at 30 fps.
    int calibrationFrames = 10;
    /// Calibrated radius smoothing during calibration: rCal x keep + r x gain.
    float calibrationKeep = 0.8f;
    float calibrationGain = 0.2f;
    /// Face confidence: own skin fill of its disk times this, clamped to 0..1.
    float faceFillConfidence = 1.3f;
    /// Radius of the inner face disk the skin model adapts from, face radii.
    float skinAdaptFaceR = 0.55f;

    // ---- Competitors: the face's neck (FaceTracker) -----------------------------------------
    /// The neck: a capsule of radius neckRadiusFaceR from neckTopFaceR to neckBottomFaceR below
    /// the face's centre along its axis, face radii.
    float neckTopFaceR = 1.1f;
    float neckBottomFaceR = 2.2f;
    float neckRadiusFaceR = 0.5f;

    // ---- Hands: acquisition (HandAcquisition) -----------------------------------------------
    /// Ellipse masked over the face before blobs are searched, half-axes in face radii.
    float acquireFaceMaskWidthFaceR = 1.35f;
    float acquireFaceMaskHeightFaceR = 1.5f;
    /// The neck masked below it: half-width and depth below the face's centre, face radii.
    float acquireNeckHalfWidthFaceR = 0.9f;
    float acquireNeckDepthFaceR = 2.4f;
    /// Disks masked over a tracked hand (R1) and over each of its rings (R2), plus one cell.
    float acquireHandMaskR1 = 1.6f;
    float acquireRingMaskR2 = 1.3f;
    /// The forearm past the last ring, masked as a line this many R2 long and this thick.
    float acquireForearmLengthR2 = 4.0f;
    float acquireForearmThicknessR2 = 3.0f;
    /// R1 of a new hand when no hand was calibrated, face radii.
    float newHandFaceR = 0.45f;
    /// The hand search's reduced frame is made finer (up to acquireMaxWidthCells wide) until a
    /// new hand's R1 spans at least this many of its cells: a far person's fist (R1 about 11 px
    /// in 640x480) is a dozen 96-cell-wide cells, and the 3x3 opening and the smallest blob
    /// (minHandBlobDisks) then decide by a cell or two whether it is seen at all. At the
    /// standard distance R1 spans more than that already and the 96 cells stay.
    float acquireMinCellsPerR1 = 3.0f;
    int acquireMaxWidthCells = 192;
    /// Smallest blob taken for a hand, in disks of the new hand's radius (pi R1^2). A fist seen
    /// from the front covers less than its disk: 0.76 disks where the face came from the cascade,
    /// whose radius (and so the guessed R1) is the larger (skin-s2 640x480, steering, frame 0:
    /// the right fist, 43 cells against 0.8 disks' 45, was never acquired).
    float minHandBlobDisks = 0.7f;
    /// The lap, which hands rest near: this many face radii below the face.
    float lapBelowFaceR = 5.0f;
    /// A blob of more than this many disks of the new hand's R1 is larger than any arm (by the
    /// body's proportions a bare forearm with its hand covers about 3, with the upper arm 6): the
    /// room's skin-coloured things, perhaps with a hand touching them. Its hand is the cell
    /// nearest the lap, and the palm lies one R1 in, towards the blob's cells within
    /// bigBlobHandZoneR1 of that cell.
    float maxArmBlobDisks = 10.0f;
    float bigBlobHandZoneR1 = 2.0f;
    /// A blob longer than this many R1 from its hand end shows a forearm beyond the palm.
    float forearmSeenR1 = 1.5f;
    /// A raised forearm (isRaisedForearm): its upper end more than raisedHandAboveShouldersFaceR
    /// face radii above the shoulders' line, the blob longer than raisedForearmMinR1 along its axis.
    float raisedHandAboveShouldersFaceR = 0.6f;
    float raisedForearmMinR1 = 3.0f;
    /// An arm hanging from its elbow (isHangingArm): the blob more than hangingArmSteepness times
    /// taller than wide between its ends (within about 18 degrees of straight down), longer than
    /// hangingArmMinR1 R1, its upper end within armFromElbowFaceR face radii of an upper arm's elbow.
    float hangingArmSteepness = 3.0f;
    float hangingArmMinR1 = 3.0f;
    /// A hand-sized blob that starts within hangingHandGapR1 R1 below a hanging arm's lower end is
    /// its hand, cut off the wrist (a watch band); the hand is then that blob's lower end.
    float hangingHandGapR1 = 2.5f;
    /// A forearm that runs on for more than this many face radii from its elbow along the blob runs
    /// into the room (a skin-coloured wall): it is not preferred as the longest.
    float maxForearmFromElbowFaceR = 5.0f;
    /// Default forearm direction (a sleeve over it): (sideways x this, 1) towards the person's
    /// side, and the chain points that way this many R1.
    float defaultForearmSideways = 0.5f;
    float defaultForearmReachR1 = 4.0f;
    /// Shoulder joints (BodyAnchors): shoulderSidewaysFaceR face radii to the person's side of the
    /// face's centre and shoulderBelowFaceR below it.
    float shoulderSidewaysFaceR = 1.7f;
    float shoulderBelowFaceR = 1.9f;
    /// A blob that comes within armFromElbowFaceR face radii of the elbow of a bare upper arm is
    /// that arm's forearm and hand: its hand is the end farthest from the elbow along the blob.
    float armFromElbowFaceR = 1.0f;
    /// On such an arm the palm lies one R1 in from its end, towards the point armHandBackR1 back
    /// along the blob; the chain starts towards the point armTowardsR1 back.
    float armHandBackR1 = 2.0f;
    float armTowardsR1 = 3.5f;
    /// Upper arms (BodyAnchors::findUpperArm): upperArmFaceR face radii from the shoulder to the
    /// elbow, upperArmRadiusFaceR half wide, hanging (upperArmOutward, 1) down and out, turned by
    /// up to upperArmSwingDeg in upperArmStepDeg steps to the angle with the most skin. Sampled
    /// from upperArmSampleFrom to upperArmSampleTo of its length (below a short sleeve, above a
    /// hand in front of the elbow), not within upperArmHandClearR1 of a hand; bare (skin that no
    /// hand owns, masked at acquisition) when bareUpperArmShare of the samples are skin.
    float upperArmFaceR = 2.45f;
    float upperArmRadiusFaceR = 0.35f;
    float upperArmOutward = 0.2f;
    float upperArmSwingDeg = 15.0f;
    float upperArmStepDeg = 5.0f;
    float upperArmSampleFrom = 0.45f;
    float upperArmSampleTo = 0.65f;
    float upperArmHandClearR1 = 1.3f;
    /// ... nor within this many R2 of a forearm ring (a forearm held across the upper arm).
    float upperArmRingClearR2 = 1.5f;
    float bareUpperArmShare = 0.85f;
    /// The upper arm's elbow gives a hand's forearm side (HandTracker::towardsForearm) only within
    /// this many face radii of the hand. A forearm in the image is about 2 face radii long (on the
    /// tuning set plain-s2 `drive` 320x240 the hand-to-elbow distance was at most 2.3 face radii
    /// wherever the elbow was used); a hand farther from the hanging elbow is on an arm that is
    /// raised or reaching forward (reach-s2 `hands_over_face`: 4.5), whose elbow is elsewhere.
    float forearmSideElbowMaxFaceR = 2.5f;
    /// The chest beside an upper arm, chestSidewaysFaceR to its side and chestBelowFaceR below the
    /// face's centre (four samples around it): an arm is bare only where the chest is not skin
    /// (clothing that reads as skin makes every arm look bare).
    float chestSidewaysFaceR = 0.8f;
    float chestBelowFaceR = 2.9f;
    /// A bare forearm is straight (BodyAnchors::straightForearmHand): rays from the elbow every
    /// forearmRayStepDeg (none within acos(forearmRayShoulderConeCos) of the way back to the
    /// shoulder), sampled every forearmRayStepR1 out to maxForearmFromElbowFaceR face radii,
    /// three across forearmRayAcrossR1 apart, two of them skin. A ray may start with
    /// forearmRayStartGapSamples misses (the elbow, estimated from the face, may lie just off the
    /// arm), then miss forearmRayGapSamples in a row; it is spoilt where it comes within
    /// forearmRayFaceStopFaceR of the face, into the neck (forearmRayNeckHalfWidthFaceR half
    /// wide, down to forearmRayNeckDepthFaceR below the face's centre), within
    /// forearmRayOtherHandStopR1 of the other hand or off the frame, and where it ends within
    /// armEndEdgeMarginR1 of the frame's sides or top. The longest run, unspoilt and at least
    /// forearmRayMinFaceR long, ends at the finger tips: the palm is forearmRayHandBackR1 back.
    float forearmRayStepDeg = 5.0f;
    float forearmRayShoulderConeCos = 0.5f;
    float forearmRayStepR1 = 0.25f;
    float forearmRayAcrossR1 = 0.3f;
    int forearmRayStartGapSamples = 4;
    int forearmRayGapSamples = 1;
    float forearmRayFaceStopFaceR = 1.2f;
    float forearmRayNeckHalfWidthFaceR = 0.9f;
    float forearmRayNeckDepthFaceR = 2.0f;
    float forearmRayOtherHandStopR1 = 1.0f;
    float forearmRayMinFaceR = 1.0f;
    float forearmRayHandBackR1 = 1.0f;
    /// An arm's skin that ends within armEndEdgeMarginR1 hand radii of the frame's sides or top
    /// may go on beyond the frame (BodyAnchors::endsAtSideOrTop): no hand at that end, neither for
    /// a straight forearm (straightForearmHand) nor for a bare arm's blob at acquisition
    /// (findHandCandidates).
    float armEndEdgeMarginR1 = 1.0f;

    // ---- Hands: tracking (HandTracker) ------------------------------------------------------
    /// Two hands closer than this many times (R1 + other R1) overlap.
    float handsOverlapScale = 1.0f;
    /// A hand whose centre lies within this many R1 + R2 of one of the other arm's rings lies on
    /// the other arm (its own motion then carries it).
    float onOtherArmR1 = 1.0f;
    /// A hand within face radius + this many R1 of the face is near it.
    float nearFaceR1 = 0.8f;
    /// Measured disk of a hand (Eq. 1-3, maxD), R1.
    float handMeasureR1 = 1.3f;
    /// Mean-shift iterations of a hand while acquiring / per frame.
    int handAcquireIterations = 8;
    int handTrackIterations = 3;
    /// Smallest own skin area of a seen hand, in disks of R1 (pi R1^2).
    float minHandAreaDisks = 0.2f;
    /// Frames of overlap after which the velocity of an overlapping hand decays (2/3 s), and the
    /// velocity kept per frame then, while not seen / while seen.
    int overlapDecayFrames = 20;
    float missVelocityKeep = 0.7f;
    float overlapVelocityKeep = 0.9f;
    /// Velocity kept per frame by an unseen hand that overlaps the other (before the decay).
    float missOverlapVelocityKeep = 1.0f;
    /// Confidences: unseen hand, overlapping hands, hand over the face.
    float handMissConfidence = 0.1f;
    float handOverlapConfidence = 0.3f;
    float handOverFaceConfidence = 0.4f;
    /// An unseen hand near one of the other arm's rings (within R1 + this many R2) is hidden by it.
    float occluderRingR2 = 1.5f;
    /// Frames an unseen hand with nothing in front of it stays before it is lost (0.13 s). Behind
    /// something, TrackerSettings::maxOccludedFrames.
    int unseenToLostFrames = 4;
    /// Skin fill of the disk above which a hand near the face is ambiguous.
    float ambiguousFaceFill = 0.85f;
    /// Frames of overlap that are pure prediction (crossing hands pass through each other within
    /// them; 0.4 s), and the pull of the measurement after them.
    int pureOverlapFrames = 12;
    float overlapPull = 0.7f;
    /// Over the face: the position is pred x keep + measured x gain.
    float overFacePredictionWeight = 0.5f;
    float overFaceMeasureWeight = 0.5f;
    /// Over the other forearm the skin measurement moves the motion-predicted hand by this fraction
    /// of its difference only (measured on the synthetic set: 0.05-0.1 keep every identity on the
    /// plain background, 0.2 does not; 0.05 is worse cluttered).
    float overArmSkinPull = 0.1f;
    /// Up to crossingFrames after the hands overlapped (0.5 s), a hand over the other forearm may be
    /// passing under it. Its flow is then that forearm's edges standing still: a flow below
    /// crossingStillFlowShare of its velocity leaves it to the velocity and its own skin, and it
    /// keeps its R1 (what the competitors leave of its skin is smaller than the hand).
    int crossingFrames = 15;
    float crossingStillFlowShare = 0.5f;
    /// Velocity update of a seen hand: vel x keep + (pos - prev) x gain, pixels per frame.
    float handVelocityKeep = 0.6f;
    float handVelocityGain = 0.4f;
    /// Hand confidence: own skin fill of its disk times this, clamped to 0..1.
    float handFillConfidence = 1.4f;
    /// R1 smoothing: r x keep + measured x gain.
    float handRadiusKeep = 0.85f;
    float handRadiusGain = 0.15f;
    /// R1 bounds, in the calibrated R1; and the smallest R1, pixels.
    float handRadiusMinCal = 0.7f;
    float handRadiusMaxCal = 1.8f;
    float minHandRadiusPx = 2.0f;

    // ---- Hands: own motion over the other forearm (HandMotion) ------------------------------
    /// The luma patch: this many R1 each side of the hand, on a grid of motionGridCells squared.
    float motionPatchHalfR1 = 2.0f;
    int motionGridCells = 48;
    /// The patch is kept while the hand lies within this many R1 + R2 of the other arm's rings.
    float motionKeepNearArmR1 = 3.0f;
    /// goodFeaturesToTrack: most corners, quality level, minimum distance (cells).
    int motionMaxCorners = 24;
    double motionCornerQuality = 0.02;
    double motionCornerMinDistanceCells = 2.0;
    /// Fewest corners found and followed for a motion.
    std::size_t motionMinCorners = 4;
    /// Lucas-Kanade window side (cells) and pyramid levels.
    int motionFlowWindowCells = 9;
    int motionFlowLevels = 2;

    // ---- Hands: the arm-end rule (HandTracker) ----------------------------------------------
    /// Samples along the arm every armEndStepR1, up to armEndSearchR1, three across armEndAcrossR1
    /// apart; a run of skin longer than armEndRunR1 (finger tips reach about 1.6) moves the hand
    /// to the run's end, armEndBackR1 back.
    float armEndStepR1 = 0.25f;
    float armEndSearchR1 = 8.0f;
    float armEndAcrossR1 = 0.35f;
    float armEndRunR1 = 2.6f;
    /// Samples of the three across that must be skin.
    int armEndMinSkinSamples = 2;
    /// The run must not come within armEndFaceStopFaceR of the face, into the neck (half-width
    /// armEndNeckHalfWidthFaceR, down to armEndNeckDepthFaceR below the face's centre) or within
    /// armEndOtherHandStopR1 of the other hand.
    float armEndFaceStopFaceR = 1.3f;
    float armEndNeckHalfWidthFaceR = 0.6f;
    float armEndNeckDepthFaceR = 2.4f;
    float armEndOtherHandStopR1 = 1.3f;
    /// With a face, a move may not bring the hand more than this many R1 closer to its shoulder
    /// (BodyAnchors): the hand is the end of the arm away from it. Some slack, as a hand crossing
    /// the other forearm (Fig. 7, 1-b) can end a little nearer its shoulder than its estimate.
    float armEndShoulderSlackR1 = 2.0f;
    /// An estimate on the elbow of a hand lowered below it (HandTracker::moveFromElbowToHand): the
    /// estimate within elbowReachUpperArms upper arms (upperArmFaceR) of its shoulder, where an
    /// elbow can be; the chain pointing down, within acos(elbowRunMinDown) of straight down; the
    /// run through it ending farther than that reach from the shoulder, where no elbow can be,
    /// at a hand: skin elbowRunHandHalfWidthR1 to both sides of the palm there (a fist is about
    /// R1 half wide, a forearm about 0.6 R1); clear of the other forearm's rings by
    /// elbowRunOtherArmClearR1.
    float elbowReachUpperArms = 1.2f;
    float elbowRunMinDown = 0.5f;
    float elbowRunHandHalfWidthR1 = 0.8f;
    float elbowRunOtherArmClearR1 = 2.0f;
    /// The arm-end check (HandTracker::checkArmEnds): a hand tracked clear of the other hand, its
    /// forearm and the face, within forearmSideElbowMaxFaceR of its elbow, is moved to its arm's
    /// far end (on a bare upper arm the straight forearm's, straightForearmHand, first; then
    /// palmAtArmEnd's) when the palm there is more than armEndCheckMinMoveR1 away, farther from
    /// the shoulder (the straight forearm's: not on the other hand; the blob's: within
    /// forearmSideElbowMaxFaceR of the elbow and off the other forearm), and a hand's width
    /// (elbowRunHandHalfWidthR1 to both sides, at most armEndHandHalfWidthFaceR face radii: R1
    /// grows with the bare wrist and forearm in the hand's skin, the face's radius does not); not
    /// while either hand sits on static skin (staticHandShare).
    float armEndCheckMinMoveR1 = 2.0f;
    float armEndHandHalfWidthFaceR = 0.35f;
    /// Hands that have overlapped for staleOverlapFrames (0.5 s) are checked against their arms'
    /// far ends (HandTracker::separateStaleOverlap): a hand whose arm, followed from its elbow,
    /// ends more than armEndCheckMinMoveR1 from the pair, within forearmSideElbowMaxFaceR of the
    /// elbow and farther from the shoulder than the elbow is, starts again there.
    int staleOverlapFrames = 15;

    // ---- Forearm chains, Eq. 4 (ChainModel) -------------------------------------------------
    /// Largest turn of the forearm's direction per frame, degrees.
    float maxForearmTurnDeg = 30.0f;
    /// Largest angle between the forearm and the hand-to-elbow direction, degrees.
    float maxElbowAngleDeg = 70.0f;
    /// The forearm window: half-side = half the chain's length + this many R2; grid side, cells.
    float forearmWindowMarginR2 = 2.0f;
    int forearmGridCells = 24;
    /// The hand's own disk, which the forearm's cells must lie outside, R1.
    float forearmHandExclusionR1 = 1.3f;
    /// Forearm cells lie within this many R2 of the chain's line.
    float forearmHalfWidthR2 = 2.5f;
    /// Forearm skin (in R2^2 areas) needed for the cells to turn the chain; below it the chain's
    /// direction is a guess, and the hand shape takes the forearm's side from the elbow instead.
    double minForearmMassR2 = 0.5;
    /// Forearm skin (R2^2 areas) the rings must see for the elbow anchor to move.
    float elbowMinChainMassR2 = 1.5f;
    /// Elbow anchor smoothing: elbow x keep + last ring x gain.
    float elbowKeep = 0.9f;
    float elbowGain = 0.1f;

    // ---- Identities (HandIdentity) ----------------------------------------------------------
    /// Hands closer than this many times (R1 + other R1) are merged (identities ambiguous).
    float mergedHandsScale = 1.2f;
    /// Frames apart after a merge before the hands count as separated (0.1 s).
    int separatedFrames = 3;

    // ---- Input and manual pick (Tracker) ----------------------------------------------------
    /// Smallest frame side accepted, pixels.
    int minFrameSidePx = 16;
    /// Smallest manual face rectangle side, pixels.
    int minSeedFaceSidePx = 4;
};

}  // namespace hd
