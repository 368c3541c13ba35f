#pragma once
// The OpenCV cascade-training inputs per class, DIR/opencv/<class>/:
//   info.dat   one line per positive image of the class: "<path> 1 x y w h" with the
//              training box (fixed aspect) of the image's target sample; paths are relative
//              to info.dat's folder, as opencv_createsamples resolves them;
//   bg.txt     one line per negative: the rendered negatives of the class, then the
//              external photographs (copied to DIR/negatives/), paths relative to bg.txt;
//   <class>.vec the normalised samples in opencv_createsamples' format (vec_file.h).
// Normalised samples: the training box cropped from the grey image (cv::COLOR_BGR2GRAY)
// and resized to the class's sample size with cv::INTER_AREA.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "training/dataset/classes.h"
#include "training/dataset/image_record.h"

namespace mjr::training {

/// info.dat content for class `cls` from the records in job order.
std::string InfoDat(const std::vector<ImageRecord>& records, const std::string& cls);

/// bg.txt content: the class's rendered negatives, then `external` (names under negatives/).
std::string BgTxt(const std::vector<ImageRecord>& records, const std::string& cls,
                  const std::vector<std::string>& external);

/// The normalised grey sample of `box` in the BGR or grey image `image`.
cv::Mat NormalisedSample(const cv::Mat& image, const PixelBox& box, const ClassSpec& spec);

}  // namespace mjr::training
