#pragma once
// A colour check after the cascades: the cascades see grey levels only, so a grey ball, a
// tyre or a bush whose shading looks like a face in grey passes them. Skin of every tone
// has a narrow chroma (Chai and Ngan, "Face segmentation using skin-color map in videophone
// applications", IEEE TCSVT 9(4), 1999): in YCrCb (ITU-R BT.601, 8-bit, OpenCV's
// COLOR_RGB2YCrCb) a pixel is skin when 133 <= Cr <= 173 and 77 <= Cb <= 127, whatever its
// luma, from the palest to the deepest tone. A detection of a face or hand class is kept
// when at least `min_share` of the pixels in the central part of its box are skin.
//
// A pixel too dark (luma below 32) or clipped (a channel at 250 or above) has no chroma to
// judge and is left out; when fewer than a quarter of the centre's pixels can be judged
// (a face in the dark), the share is unknown and the detection is kept: the check cannot
// tell. What it costs: a victim whose face is covered (a grey helmet or mask) or lit by
// strongly coloured light is dropped too (docs/NOTES.md, issue 12, has the measured
// recall on the test sets).
// The dissertation's section 6.9 asks for ways to lower false positives; this is one of
// the classic second stages of face detection (a cascade first, a colour check after).

#include <opencv2/core.hpp>

#include "sensor/cascade_detector.h"

#include <optional>
#include <string>
#include <vector>

namespace mjr::sensor {

/// The chroma box of skin, 8-bit YCrCb (Chai and Ngan 1999).
struct SkinChroma {
  int cr_min = 133, cr_max = 173;
  int cb_min = 77, cb_max = 127;
};

/// Share in [0, 1] of the judged pixels of the central part of `box` (its middle `centre`
/// of each side, centred) of `rgb` (CV_8UC3, RGB order) whose chroma is skin's; unset when fewer than a quarter of the part's pixels can be
/// judged (too dark or clipped) or nothing of the box lies in the image. Throws
/// std::invalid_argument for an image that is not CV_8UC3 or a `centre` outside (0, 1].
std::optional<double> SkinShare(const cv::Mat& rgb, const cv::Rect& box, double centre = 0.6,
                                const SkinChroma& chroma = {});

/// The pixels of `rgb` (CV_8UC3, RGB order) the skin check could accept: 1 where the chroma
/// is skin's or the pixel cannot be judged (too dark or clipped), 0 elsewhere; CV_8UC1. A
/// window whose centre holds a share s of them has a skin share of at most s over its judged
/// pixels, or an unknown one (then s > 3/4): the vision sensor drops windows below half its
/// gate's share before the cascades run (WindowMask, sensor/cascade_detector.h).
cv::Mat SkinCandidates(const cv::Mat& rgb, const SkinChroma& chroma = {});

/// The skin check as a detector stage: which classes it applies to and the share they need.
struct SkinGate {
  double min_share = 0;  ///< [0, 1]; 0 = off
  double centre = 0.6;   ///< middle share of the box's sides that is checked, (0, 1]
  std::vector<std::string> classes = {"face_frontal", "face_left", "face_right", "face_lying",
                                      "hand"};

  bool enabled() const { return min_share > 0; }
  bool AppliesTo(const std::string& cls) const;
  /// True when a detection of `cls` at `box` in `rgb` passes: always for other classes,
  /// when off, or when the share is unknown.
  bool Passes(const cv::Mat& rgb, const std::string& cls, const cv::Rect& box) const;
  /// The prefilter for the cascades of its classes: SkinCandidates of `rgb`, this centre,
  /// half this share (a margin: the check itself judges the grouped box, not each window).
  WindowMask Prefilter(const cv::Mat& rgb) const;
  /// Throws std::invalid_argument naming the bad value.
  void Validate() const;
};

}  // namespace mjr::sensor
