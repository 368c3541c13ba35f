// Cascades: integral images and feature values against brute-force pixel sums, the XML
// reader and writer against OpenCV's own files and loader, and our evaluator against
// cv::CascadeClassifier on windows cut from rendered images.

#include "sensor/cascade.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/random.h"
#include "sensor/cascade_evaluator.h"

namespace mjr::sensor {
namespace {

const std::string kOpenCvData = "/usr/share/opencv4/";

cv::Mat RandomImage(Rng& rng, int w, int h) {
  cv::Mat m(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) m.at<uchar>(y, x) = static_cast<uchar>(rng.UniformInt(0, 255));
  }
  return m;
}

// OpenCV's definition of the tilted integral: T(X, Y) = sum of I(x, y) over y < Y and
// |x − X + 1| <= Y − y − 1 (pixels outside the image count 0).
long BruteTilted(const cv::Mat& img, int X, int Y) {
  long s = 0;
  for (int y = 0; y < Y && y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      if (std::abs(x - X + 1) <= Y - y - 1) s += img.at<uchar>(y, x);
    }
  }
  return s;
}

long BruteRect(const cv::Mat& img, int x0, int y0, int w, int h) {
  long s = 0;
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) s += img.at<uchar>(y, x);
  }
  return s;
}

long BruteTiltedRect(const cv::Mat& img, int x, int y, int w, int h) {
  return BruteTilted(img, x, y) - BruteTilted(img, x - h, y + h) - BruteTilted(img, x + w, y + w) +
         BruteTilted(img, x + w - h, y + w + h);
}

TEST(CascadeTest, IntegralImagesEqualBruteForceSums) {
  Rng rng(3);
  const cv::Mat img = RandomImage(rng, 23, 17);
  const IntegralImages ii = IntegralImages::Of(img, true);
  ASSERT_EQ(ii.width(), 23);
  ASSERT_EQ(ii.height(), 17);
  for (int Y = 0; Y <= 17; ++Y) {
    for (int X = 0; X <= 23; ++X)
      ASSERT_EQ(ii.tilted.at<int>(Y, X), BruteTilted(img, X, Y)) << X << "," << Y;
  }
  for (int k = 0; k < 200; ++k) {
    const int w = static_cast<int>(rng.UniformInt(0, 10)),
              h = static_cast<int>(rng.UniformInt(0, 8));
    const int x = static_cast<int>(rng.UniformInt(0, 23 - w)),
              y = static_cast<int>(rng.UniformInt(0, 17 - h));
    EXPECT_EQ(ii.RectSum(x, y, w, h), BruteRect(img, x, y, w, h));
  }
  // A 45° rectangle of sides w√2 and h√2 covers 2wh pixels.
  const IntegralImages ones = IntegralImages::Of(cv::Mat(20, 20, CV_8UC1, cv::Scalar(1)), true);
  for (int w = 1; w <= 4; ++w) {
    for (int h = 1; h <= 4; ++h) EXPECT_EQ(ones.TiltedSum(6, 2, w, h), 2 * w * h) << w << "x" << h;
  }
}

// A random Haar or LBP cascade over a W×H window: `stages` stages of `trees` stumps (or
// depth-2 trees), thresholds set so that about half of `sample` windows go each way.
CascadeModel RandomCascade(Rng& rng, CascadeFeatureType type, int W, int H, int stages, int trees,
                           const std::vector<cv::Mat>& sample) {
  CascadeModel m;
  m.type = type;
  m.width = W;
  m.height = H;
  const int nfeat = stages * trees * 2;
  for (int i = 0; i < nfeat; ++i) {
    if (type == CascadeFeatureType::kLbp) {
      LbpFeature f;
      f.w = static_cast<int>(rng.UniformInt(1, W / 3));
      f.h = static_cast<int>(rng.UniformInt(1, H / 3));
      f.x = static_cast<int>(rng.UniformInt(0, W - 3 * f.w));
      f.y = static_cast<int>(rng.UniformInt(0, H - 3 * f.h));
      m.lbp.push_back(f);
      continue;
    }
    HaarFeature f;
    f.tilted = i % 3 == 2;
    for (int r = 0; r < (i % 4 == 0 ? 3 : 2); ++r) {
      HaarRect rect;
      if (f.tilted) {
        rect.w = static_cast<int>(rng.UniformInt(1, W / 3));
        rect.h = static_cast<int>(rng.UniformInt(1, W / 3));
        rect.x = static_cast<int>(rng.UniformInt(rect.h, W - rect.w));
        rect.y = static_cast<int>(rng.UniformInt(0, H - rect.w - rect.h));
      } else {
        rect.w = static_cast<int>(rng.UniformInt(1, W - 1));
        rect.h = static_cast<int>(rng.UniformInt(1, H - 1));
        rect.x = static_cast<int>(rng.UniformInt(0, W - rect.w));
        rect.y = static_cast<int>(rng.UniformInt(0, H - rect.h));
      }
      rect.weight = r == 0 ? -1.0f : static_cast<float>(rng.UniformInt(1, 3));
      f.rects.push_back(rect);
    }
    m.haar.push_back(f);
  }
  for (int s = 0; s < stages; ++s) m.stages.push_back({-0.5, {}});
  int next = 0;
  for (int s = 0; s < stages; ++s) {
    for (int t = 0; t < trees; ++t) {
      CascadeTree tree;
      const bool deep = t % 2 == 1;
      tree.nodes.push_back({0, deep ? 1 : -1, next++, 0, {}});
      if (deep) {
        tree.nodes[0] = {1, 0, tree.nodes[0].feature, 0, {}};
        tree.nodes.push_back({-1, -2, next++, 0, {}});
        tree.leaves = {0.8, -1.0, 1.2};
      } else {
        tree.leaves = {-1.0, 1.0};
      }
      for (int s2 = 0; s2 < 8; ++s2) {
        for (CascadeNode& n : tree.nodes)
          n.subset[s2] = static_cast<int>(rng.NextU64() & 0xffffffffu);
      }
      m.stages[s].trees.push_back(tree);
    }
  }
  // Thresholds at the median feature value over the sample.
  if (type == CascadeFeatureType::kHaar) {
    CascadeModel probe = m;
    const CascadeEvaluator ev(probe);
    for (CascadeStage& st : m.stages) {
      for (CascadeTree& t : st.trees) {
        for (CascadeNode& n : t.nodes) {
          std::vector<double> v;
          for (const cv::Mat& w : sample) {
            const IntegralImages ii = IntegralImages::Of(w, true);
            v.push_back(ev.HaarValue(ii, n.feature, 0, 0, ev.InverseNorm(ii, 0, 0)));
          }
          std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
          n.threshold = v[v.size() / 2];
        }
      }
    }
  }
  return m;
}

TEST(CascadeTest, HaarAndLbpValuesEqualBruteForce) {
  Rng rng(5);
  std::vector<cv::Mat> sample;
  for (int i = 0; i < 20; ++i) sample.push_back(RandomImage(rng, 24, 24));
  const CascadeModel haar = RandomCascade(rng, CascadeFeatureType::kHaar, 24, 24, 2, 4, sample);
  const CascadeModel lbp = RandomCascade(rng, CascadeFeatureType::kLbp, 24, 24, 2, 4, sample);
  const CascadeEvaluator eh(haar), el(lbp);
  for (int k = 0; k < 50; ++k) {
    const cv::Mat img = RandomImage(rng, 40, 36);
    const IntegralImages ii = IntegralImages::Of(img, true);
    const int x = static_cast<int>(rng.UniformInt(0, 16)),
              y = static_cast<int>(rng.UniformInt(0, 12));
    for (int f = 0; f < haar.feature_count(); ++f) {
      double brute = 0;
      for (const HaarRect& r : haar.haar[f].rects) {
        const long s = haar.haar[f].tilted ? BruteTiltedRect(img, x + r.x, y + r.y, r.w, r.h)
                                           : BruteRect(img, x + r.x, y + r.y, r.w, r.h);
        brute += r.weight * static_cast<double>(s);
      }
      EXPECT_NEAR(eh.HaarSum(ii, f, x, y), brute, 1e-6 * std::abs(brute) + 1e-3) << "feature " << f;
    }
    for (int f = 0; f < lbp.feature_count(); ++f) {
      const LbpFeature& l = lbp.lbp[f];
      auto block = [&](int i, int j) {
        return BruteRect(img, x + l.x + j * l.w, y + l.y + i * l.h, l.w, l.h);
      };
      const long c = block(1, 1);
      const int code = (block(0, 0) >= c) << 7 | (block(0, 1) >= c) << 6 | (block(0, 2) >= c) << 5 |
                       (block(1, 2) >= c) << 4 | (block(2, 2) >= c) << 3 | (block(2, 1) >= c) << 2 |
                       (block(2, 0) >= c) << 1 | (block(1, 0) >= c);
      EXPECT_EQ(el.LbpCode(ii, f, x, y), code);
    }
    // The norm: 1/(A σ) over the window inset by one pixel.
    const double A = 22.0 * 22.0;
    double s = 0, s2 = 0;
    for (int yy = y + 1; yy < y + 23; ++yy) {
      for (int xx = x + 1; xx < x + 23; ++xx) {
        s += img.at<uchar>(yy, xx);
        s2 += img.at<uchar>(yy, xx) * static_cast<double>(img.at<uchar>(yy, xx));
      }
    }
    EXPECT_NEAR(eh.InverseNorm(ii, x, y), 1.0 / std::sqrt(A * s2 - s * s),
                1e-7 / std::sqrt(A * s2 - s * s));
  }
}

cv::CascadeClassifier OpenCvLoad(const std::string& xml) {
  cv::FileStorage fs(xml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::CascadeClassifier c;
  EXPECT_TRUE(c.read(fs.getFirstTopLevelNode()));
  EXPECT_FALSE(c.empty());
  return c;
}

// Grey windows cut from rendered images (the worlds' contact sheets), at random positions
// and scales, each exactly the model's window size.
std::vector<cv::Mat> RenderedWindows(Rng& rng, int W, int H, int n) {
  std::vector<cv::Mat> sheets;
  for (const char* w :
       {"office", "house", "street", "rubble", "reactor_hall", "warehouse", "car_park", "park"}) {
    cv::Mat g = cv::imread(std::string(MJRESCUE_SOURCE_DIR) + "/docs/worlds/" + w + ".png",
                           cv::IMREAD_GRAYSCALE);
    if (!g.empty()) sheets.push_back(g);
  }
  EXPECT_EQ(sheets.size(), 8u);
  std::vector<cv::Mat> out;
  while (static_cast<int>(out.size()) < n) {
    const cv::Mat& s = sheets[rng.UniformInt(0, static_cast<int64_t>(sheets.size()) - 1)];
    const double scale = rng.Uniform(1.0, 6.0);
    const int cw = std::min(s.cols, static_cast<int>(W * scale)),
              ch = std::min(s.rows, static_cast<int>(H * scale));
    const int x = static_cast<int>(rng.UniformInt(0, s.cols - cw)),
              y = static_cast<int>(rng.UniformInt(0, s.rows - ch));
    cv::Mat win;
    cv::resize(s(cv::Rect(x, y, cw, ch)), win, cv::Size(W, H), 0, 0, cv::INTER_AREA);
    out.push_back(win);
  }
  return out;
}

// Accept/reject of OpenCV and ours on `n` windows; returns how many OpenCV accepted.
int CompareWithOpenCv(const CascadeModel& m, int n, uint64_t seed) {
  Rng rng(seed);
  cv::CascadeClassifier cv_cascade = OpenCvLoad(CascadeToXml(m));
  const CascadeEvaluator ours(m);
  const bool tilted = m.type == CascadeFeatureType::kHaar;
  int accepted = 0, disagree = 0;
  for (const cv::Mat& w : RenderedWindows(rng, m.width, m.height, n)) {
    std::vector<cv::Rect> found;
    cv_cascade.detectMultiScale(w, found, 1.1, 0, 0, cv::Size(m.width, m.height),
                                cv::Size(m.width, m.height));
    const bool cv_accepts = found.size() == 1;
    const bool we_accept = ours.Accepts(IntegralImages::Of(w, tilted), 0, 0);
    accepted += cv_accepts;
    disagree += cv_accepts != we_accept;
  }
  EXPECT_EQ(disagree, 0) << "of " << n << " windows";
  return accepted;
}

TEST(CascadeTest, StockCascadesLoadAndRoundTripThroughOurWriter) {
  for (const char* f :
       {"haarcascades/haarcascade_frontalface_alt2.xml", "haarcascades/haarcascade_fullbody.xml",
        "lbpcascades/lbpcascade_frontalface_improved.xml"}) {
    SCOPED_TRACE(f);
    const CascadeModel m = LoadCascade(kOpenCvData + f);
    EXPECT_GT(m.stages.size(), 10u);
    const std::string xml = CascadeToXml(m);
    EXPECT_EQ(CascadeToXml(ParseCascade(xml, "rewritten.xml")), xml);  // stable
    OpenCvLoad(xml);
  }
  const CascadeModel alt2 =
      LoadCascade(kOpenCvData + "haarcascades/haarcascade_frontalface_alt2.xml");
  EXPECT_EQ(alt2.stages[0].trees[0].nodes.size(), 2u);  // depth-2 trees
  const CascadeModel body = LoadCascade(kOpenCvData + "haarcascades/haarcascade_fullbody.xml");
  EXPECT_EQ(body.width, 14);
  EXPECT_EQ(body.height, 28);
  bool any_tilted = false;
  for (const HaarFeature& h : body.haar) any_tilted = any_tilted || h.tilted;
  EXPECT_TRUE(any_tilted);
}

TEST(CascadeTest, OurEvaluatorAcceptsExactlyTheWindowsOpenCvAccepts) {
  // 10,000 windows in all: stock cascades (mostly rejections), and random Haar (tilted
  // included) and LBP cascades on square and tall windows that accept about a tenth.
  CompareWithOpenCv(LoadCascade(kOpenCvData + "haarcascades/haarcascade_frontalface_alt2.xml"),
                    1500, 11);
  CompareWithOpenCv(LoadCascade(kOpenCvData + "haarcascades/haarcascade_fullbody.xml"), 1500, 12);
  CompareWithOpenCv(LoadCascade(kOpenCvData + "lbpcascades/lbpcascade_frontalface_improved.xml"),
                    1500, 13);
  Rng rng(17);
  for (const auto& [W, H] : {std::pair{20, 20}, std::pair{20, 30}}) {
    const std::vector<cv::Mat> sample = RenderedWindows(rng, W, H, 200);
    const int a = CompareWithOpenCv(
        RandomCascade(rng, CascadeFeatureType::kHaar, W, H, 3, 4, sample), 1500, 21);
    EXPECT_GT(a, 20) << W << "x" << H;
    EXPECT_LT(a, 1400) << W << "x" << H;
    const int b = CompareWithOpenCv(
        RandomCascade(rng, CascadeFeatureType::kLbp, W, H, 3, 4, sample), 500, 22);
    EXPECT_GT(b, 5) << W << "x" << H;
    EXPECT_LT(b, 495) << W << "x" << H;
  }
}

TEST(CascadeTest, WindowScannerPassesTheSameStagesAsTheEvaluatorAtEveryPosition) {
  // Every window of a rendered sheet (scaled down so the test stays short), stages passed
  // compared, not only accept/reject: stock cascades of stumps, of depth-2 trees and with
  // tilted features, and random Haar and LBP cascades on square and tall windows.
  cv::Mat sheet = cv::imread(std::string(MJRESCUE_SOURCE_DIR) + "/docs/worlds/street.png",
                             cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(sheet.empty());
  cv::resize(sheet, sheet, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  Rng rng(31);
  std::vector<CascadeModel> models = {
      LoadCascade(kOpenCvData + "haarcascades/haarcascade_frontalface_alt2.xml"),
      LoadCascade(kOpenCvData + "haarcascades/haarcascade_frontalface_default.xml"),  // stumps
      LoadCascade(kOpenCvData + "haarcascades/haarcascade_fullbody.xml"),
      LoadCascade(kOpenCvData + "lbpcascades/lbpcascade_frontalface_improved.xml")};
  for (const auto& [W, H] : {std::pair{20, 20}, std::pair{20, 30}}) {
    const std::vector<cv::Mat> sample = RenderedWindows(rng, W, H, 200);
    models.push_back(RandomCascade(rng, CascadeFeatureType::kHaar, W, H, 3, 4, sample));
    models.push_back(RandomCascade(rng, CascadeFeatureType::kLbp, W, H, 3, 4, sample));
  }
  for (size_t k = 0; k < models.size(); ++k) {
    const CascadeEvaluator ev(models[k]);
    const IntegralImages ii = IntegralImages::Of(sheet, true);
    const WindowScanner scan(ev, ii);
    int differ = 0, deep = 0;
    // One position past each border too: both must refuse it.
    for (int y = -1; y + models[k].height <= sheet.rows + 1; ++y) {
      for (int x = -1; x + models[k].width <= sheet.cols + 1; ++x) {
        const int a = ev.StagesPassed(ii, x, y);
        differ += a != scan.StagesPassed(x, y);
        deep += a >= 2;
      }
    }
    EXPECT_EQ(differ, 0) << "model " << k;
    EXPECT_GT(deep, 0) << "model " << k << ": no window reached the third stage";
  }
}

TEST(CascadeTest, LowContrastWindowsAreRejectedBeforeAnyStage) {
  // OpenCV's gate: σ <= 10 grey levels never passes, whatever the cascade.
  Rng rng(2);
  const std::vector<cv::Mat> sample = RenderedWindows(rng, 20, 20, 50);
  const CascadeEvaluator ev(RandomCascade(rng, CascadeFeatureType::kHaar, 20, 20, 1, 2, sample));
  cv::Mat flat(20, 20, CV_8UC1, cv::Scalar(128));
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x)
      flat.at<uchar>(y, x) = static_cast<uchar>(((x + y) % 2) ? 137 : 119);  // σ = 9
  }
  EXPECT_EQ(ev.StagesPassed(IntegralImages::Of(flat, true), 0, 0), -1);
  // Outside the image.
  EXPECT_EQ(ev.StagesPassed(IntegralImages::Of(flat, true), 1, 0), -1);
}

TEST(CascadeTest, MalformedFilesNameTheFileAndTheElement) {
  const std::string stock = kOpenCvData + "haarcascades/haarcascade_frontalface_alt2.xml";
  std::string xml;
  {
    std::ifstream in(stock);
    std::stringstream ss;
    ss << in.rdbuf();
    xml = ss.str();
  }
  auto error_of = [](const std::string& text) {
    try {
      ParseCascade(text, "bad.xml");
    } catch (const CascadeError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Cut in the middle of a number on a known line: the parser's line is named.
  const size_t cut = xml.find("e-01", xml.size() / 2);
  const int line =
      static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(cut), '\n')) + 1;
  const std::string truncated = error_of(xml.substr(0, cut) + "e-");
  EXPECT_EQ(truncated.rfind("bad.xml:", 0), 0u) << truncated;
  EXPECT_NE(truncated.find("malformed XML"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find(":" + std::to_string(line) + ":"), std::string::npos)
      << truncated << " line " << line;
  std::string renamed = CascadeToXml(LoadCascade(stock));
  for (int k = 0; k < 2; ++k) renamed.replace(renamed.find("stageThreshold>"), 15, "stageThresh>");
  const std::string no_threshold = error_of(renamed);
  EXPECT_NE(no_threshold.find("bad.xml: cascade/stages/_[0]/stageThreshold: missing"),
            std::string::npos)
      << no_threshold;
  std::string bad_feature = CascadeToXml(LoadCascade(stock));
  const size_t at = bad_feature.find("<featureType>HAAR");
  bad_feature.replace(at, 17, "<featureType>HOG");
  EXPECT_NE(error_of(bad_feature).find("cascade/featureType: must be HAAR or LBP, not 'HOG'"),
            std::string::npos);
  EXPECT_THROW(LoadCascade("/nonexistent/cascade.xml"), CascadeError);
}

// OpenCV 4.6's XML parser reads past its buffer on these (tests/fuzz/corpus/cascade/crash-*);
// ParseCascade refuses them first, naming the line, or makes them safe to read.
TEST(CascadeTest, TextThatOpenCvsParserMisreadsIsRefusedWithItsLine) {
  auto error_of = [](const std::string& text) {
    try {
      ParseCascade(text, "bad.xml");
    } catch (const CascadeError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error_of("<?xml n="),
            "bad.xml:1: malformed XML: the text ends inside a tag or before the closing tag");
  EXPECT_EQ(error_of("<?xml version=\"1.0\"?>\n<opencv_storage>\n<cascade n=  \n"),
            "bad.xml:3: malformed XML: the text ends inside a tag or before the closing tag");
  EXPECT_EQ(error_of(std::string("<?xml version=\"1.0\"?>\n<a n=\0\"1\"></a>", 36)),
            "bad.xml:2: malformed XML: a NUL byte (XML text has none)");
  EXPECT_EQ(error_of(" \n\t"), "bad.xml: empty file");
  // A carriage return after '=' (OpenCV followed a null pointer): now a plain parse error.
  const std::string cr = error_of("<?xml n=\r>");
  EXPECT_EQ(cr.rfind("bad.xml:", 0), 0u) << cr;
  EXPECT_NE(cr.find("malformed XML"), std::string::npos) << cr;
  // CR LF line ends are XML's too: a stock cascade written with them loads as it is.
  const std::string stock = kOpenCvData + "haarcascades/haarcascade_frontalface_alt2.xml";
  std::string crlf;
  for (char c : CascadeToXml(LoadCascade(stock))) {
    if (c == '\n') crlf.push_back('\r');
    crlf.push_back(c);
  }
  EXPECT_EQ(CascadeToXml(ParseCascade(crlf, "crlf.xml")), CascadeToXml(LoadCascade(stock)));
  // A node index or rectangle that is no 32-bit integer (casting it was undefined).
  std::string huge = CascadeToXml(LoadCascade(stock));
  const size_t nodes = huge.find("<internalNodes>");
  const size_t first = huge.find_first_not_of(" \n", nodes + 15);
  huge.replace(first, huge.find(' ', first) - first, "2.5e11");
  EXPECT_NE(error_of(huge).find("bad.xml: cascade/stages/_[0]/weakClassifiers/_[0]/"
                                "internalNodes[0]: expected a 32-bit integer, got 2.5e+11"),
            std::string::npos)
      << error_of(huge);
}

}  // namespace
}  // namespace mjr::sensor
