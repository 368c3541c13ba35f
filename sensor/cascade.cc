#include "sensor/cascade.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "common/file_io.h"

namespace mjr::sensor {
namespace {

std::string Print(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Reads cv::FileNodes of one file, naming the element in every message.
class NodeReader {
 public:
  explicit NodeReader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& message) const {
    throw CascadeError(name_ + ": " + path + ": " + message);
  }
  cv::FileNode Need(const cv::FileNode& parent, const std::string& key,
                    const std::string& path) const {
    const cv::FileNode n = parent[key];
    if (n.empty() || n.isNone()) Fail(path + "/" + key, "missing");
    return n;
  }
  double Real(const cv::FileNode& n, const std::string& path) const {
    if (!n.isReal() && !n.isInt()) Fail(path, "expected a number");
    return static_cast<double>(n);
  }
  // An element of a number list that must be a 32-bit integer (casting any other double
  // is undefined behaviour; found by tests/fuzz/cascade_fuzz).
  int Integer(const std::vector<double>& v, size_t i, const std::string& path) const {
    if (!(v[i] >= -2147483648.0 && v[i] <= 2147483647.0) || v[i] != std::floor(v[i])) {
      Fail(path + "[" + std::to_string(i) + "]",
           "expected a 32-bit integer, got " + Print(v[i]));
    }
    return static_cast<int>(v[i]);
  }
  // One that must fit a float.
  float Float(const std::vector<double>& v, size_t i, const std::string& path) const {
    if (!(std::fabs(v[i]) <= 3.0e38)) {
      Fail(path + "[" + std::to_string(i) + "]",
           "expected a number of float range, got " + Print(v[i]));
    }
    return static_cast<float>(v[i]);
  }
  int Int(const cv::FileNode& n, const std::string& path) const {
    if (!n.isInt()) Fail(path, "expected an integer");
    return static_cast<int>(n);
  }
  std::string String(const cv::FileNode& n, const std::string& path) const {
    if (!n.isString()) Fail(path, "expected a string");
    return static_cast<std::string>(n);
  }
  // A sequence of numbers (an inline list).
  std::vector<double> Numbers(const cv::FileNode& n, const std::string& path) const {
    if (!n.isSeq()) Fail(path, "expected a list of numbers");
    std::vector<double> out;
    out.reserve(n.size());
    for (size_t i = 0; i < n.size(); ++i)
      out.push_back(Real(n[static_cast<int>(i)], path + "[" + std::to_string(i) + "]"));
    return out;
  }
  cv::FileNode Seq(const cv::FileNode& parent, const std::string& key,
                   const std::string& path) const {
    const cv::FileNode n = Need(parent, key, path);
    if (!n.isSeq()) Fail(path + "/" + key, "expected a sequence");
    return n;
  }

 private:
  std::string name_;
};

// OpenCV's XML parser reports "(line): reason" in the exception's function field.
std::string XmlError(const std::string& name, const cv::Exception& e) {
  const std::string& f = e.func;
  const size_t close = f.find("): ");
  if (!f.empty() && f[0] == '(' && close != std::string::npos) {
    return name + ":" + f.substr(1, close - 1) + ": malformed XML: " + f.substr(close + 3) +
           " (OpenCV " + e.err + ")";
  }
  return name + ": malformed XML (OpenCV " + e.err + (f.empty() ? "" : ", " + f) + ")";
}

// OpenCV 4.6's XML parser misreads some text that is not XML, reading past its buffer or
// through a null pointer (found by tests/fuzz/cascade_fuzz): an attribute's '=' followed by
// white space and the end of the text (`<?xml n=`), a NUL byte (which it takes for that
// end), and a carriage return after '=' (`<?xml n=\r>`). So the text goes to OpenCV only
// after XML's own end-of-line handling (CR LF and lone CR become LF, as every XML processor
// must do: the lines stay the same), and only when it has no NUL and ends with '>', as every
// well-formed XML document does.
std::string TextOpenCvReadsSafely(const std::string& xml, const std::string& name) {
  const size_t nul = xml.find('\0');
  if (nul != std::string::npos) {
    const long line = 1 + std::count(xml.begin(), xml.begin() + static_cast<long>(nul), '\n');
    throw CascadeError(name + ":" + std::to_string(line) +
                       ": malformed XML: a NUL byte (XML text has none)");
  }
  std::string text;
  text.reserve(xml.size());
  for (size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] != '\r') {
      text.push_back(xml[i]);
    } else if (i + 1 == xml.size() || xml[i + 1] != '\n') {
      text.push_back('\n');
    }
  }
  const size_t last = text.find_last_not_of(" \t\n");
  if (last == std::string::npos) throw CascadeError(name + ": empty file");
  if (text[last] != '>') {
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(last), '\n');
    throw CascadeError(name + ":" + std::to_string(line) +
                       ": malformed XML: the text ends inside a tag or before the closing tag");
  }
  return text;
}

std::string Item(const std::string& path, size_t i) {
  return path + "/_[" + std::to_string(i) + "]";
}

CascadeTree ReadTree(const NodeReader& r, const cv::FileNode& n, const std::string& path,
                     bool lbp) {
  const std::vector<double> nodes =
      r.Numbers(r.Need(n, "internalNodes", path), path + "/internalNodes");
  const size_t per = lbp ? 11 : 4;
  if (nodes.empty() || nodes.size() % per != 0) {
    r.Fail(path + "/internalNodes", "expected " + std::to_string(per) + " numbers per node, got " +
                                        std::to_string(nodes.size()) + " numbers");
  }
  CascadeTree t;
  for (size_t k = 0; k < nodes.size(); k += per) {
    CascadeNode node;
    const std::string np = path + "/internalNodes";
    node.left = r.Integer(nodes, k, np);
    node.right = r.Integer(nodes, k + 1, np);
    node.feature = r.Integer(nodes, k + 2, np);
    if (lbp) {
      for (int s = 0; s < 8; ++s) node.subset[s] = r.Integer(nodes, k + 3 + s, np);
    } else {
      node.threshold = nodes[k + 3];
    }
    t.nodes.push_back(node);
  }
  t.leaves = r.Numbers(r.Need(n, "leafValues", path), path + "/leafValues");
  return t;
}

HaarFeature ReadHaarFeature(const NodeReader& r, const cv::FileNode& n, const std::string& path) {
  HaarFeature f;
  const cv::FileNode rects = r.Seq(n, "rects", path);
  for (size_t i = 0; i < rects.size(); ++i) {
    const std::string rp = Item(path + "/rects", i);
    const std::vector<double> v = r.Numbers(rects[static_cast<int>(i)], rp);
    if (v.size() != 5)
      r.Fail(rp, "expected x y w h weight, got " + std::to_string(v.size()) + " numbers");
    f.rects.push_back({r.Integer(v, 0, rp), r.Integer(v, 1, rp), r.Integer(v, 2, rp),
                       r.Integer(v, 3, rp), r.Float(v, 4, rp)});
  }
  const cv::FileNode tilted = n["tilted"];
  if (!tilted.empty() && !tilted.isNone()) f.tilted = r.Int(tilted, path + "/tilted") != 0;
  return f;
}

LbpFeature ReadLbpFeature(const NodeReader& r, const cv::FileNode& n, const std::string& path) {
  const std::vector<double> v = r.Numbers(r.Need(n, "rect", path), path + "/rect");
  if (v.size() != 4)
    r.Fail(path + "/rect", "expected x y w h, got " + std::to_string(v.size()) + " numbers");
  const std::string rp = path + "/rect";
  return {r.Integer(v, 0, rp), r.Integer(v, 1, rp), r.Integer(v, 2, rp), r.Integer(v, 3, rp)};
}

const char* FeatureTypeName(CascadeFeatureType t) {
  return t == CascadeFeatureType::kHaar ? "HAAR" : "LBP";
}

}  // namespace

void CascadeModel::Validate(const std::string& name) const {
  auto fail = [&](const std::string& path, const std::string& m) {
    throw CascadeError(name + ": " + path + ": " + m);
  };
  const int min_size = type == CascadeFeatureType::kHaar ? 3 : 1;
  if (width < min_size || height < min_size) {
    fail("cascade/width", "window " + std::to_string(width) + "x" + std::to_string(height) +
                              " is smaller than " + std::to_string(min_size) + "x" +
                              std::to_string(min_size));
  }
  if (stages.empty()) fail("cascade/stages", "no stages");
  const int nf = feature_count();
  for (size_t s = 0; s < stages.size(); ++s) {
    const std::string sp = Item("cascade/stages", s);
    if (stages[s].trees.empty()) fail(sp + "/weakClassifiers", "no weak classifiers");
    for (size_t t = 0; t < stages[s].trees.size(); ++t) {
      const CascadeTree& tree = stages[s].trees[t];
      const std::string tp = Item(sp + "/weakClassifiers", t);
      const int n = static_cast<int>(tree.nodes.size());
      if (n == 0) fail(tp + "/internalNodes", "empty tree");
      if (tree.leaves.size() != tree.nodes.size() + 1) {
        fail(tp + "/leafValues", std::to_string(tree.leaves.size()) + " leaves for " +
                                     std::to_string(n) + " nodes (needs nodes + 1)");
      }
      for (int k = 0; k < n; ++k) {
        const CascadeNode& node = tree.nodes[k];
        for (int child : {node.left, node.right}) {
          if (child > 0 ? child >= n || child <= k : -child > n) {
            fail(tp + "/internalNodes", "node " + std::to_string(k) + " has child " +
                                            std::to_string(child) + " outside the tree");
          }
        }
        if (node.feature < 0 || node.feature >= nf) {
          fail(tp + "/internalNodes", "feature index " + std::to_string(node.feature) +
                                          " outside the " + std::to_string(nf) + " features");
        }
      }
    }
  }
  for (size_t i = 0; i < haar.size() && type == CascadeFeatureType::kHaar; ++i) {
    const HaarFeature& f = haar[i];
    const std::string fp = Item("cascade/features", i);
    if (f.rects.size() < 2 || f.rects.size() > 3)
      fail(fp + "/rects", "a Haar feature has 2 or 3 rectangles");
    for (const HaarRect& r : f.rects) {
      const bool inside = f.tilted ? (r.x - r.h >= 0 && r.y >= 0 && r.x + r.w <= width &&
                                      r.y + r.w + r.h <= height && r.w >= 0 && r.h >= 0)
                                   : (r.x >= 0 && r.y >= 0 && r.w >= 0 && r.h >= 0 &&
                                      r.x + r.w <= width && r.y + r.h <= height);
      if (!inside) {
        fail(fp + "/rects", std::string(f.tilted ? "tilted " : "") + "rectangle " +
                                std::to_string(r.x) + " " + std::to_string(r.y) + " " +
                                std::to_string(r.w) + " " + std::to_string(r.h) + " leaves the " +
                                std::to_string(width) + "x" + std::to_string(height) + " window");
      }
    }
  }
  for (size_t i = 0; i < lbp.size() && type == CascadeFeatureType::kLbp; ++i) {
    const LbpFeature& f = lbp[i];
    if (f.x < 0 || f.y < 0 || f.w < 1 || f.h < 1 || f.x + 3 * f.w > width ||
        f.y + 3 * f.h > height) {
      fail(Item("cascade/features", i) + "/rect",
           "3x3 blocks of " + std::to_string(f.w) + "x" + std::to_string(f.h) + " at " +
               std::to_string(f.x) + "," + std::to_string(f.y) + " leave the window");
    }
  }
}

CascadeModel ParseCascade(const std::string& xml, const std::string& name) {
  const NodeReader r(name);
  const std::string text = TextOpenCvReadsSafely(xml, name);
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_XML);
  } catch (const cv::Exception& e) {
    throw CascadeError(XmlError(name, e));
  }
  if (!fs.isOpened()) throw CascadeError(name + ": not an OpenCV XML file");
  CascadeModel m;
  try {
    const cv::FileNode root = fs.getFirstTopLevelNode();
    if (root.empty() || !root.isMap())
      r.Fail("cascade", "missing (the file's first node is not a map)");
    const std::string c = "cascade";
    if (r.String(r.Need(root, "stageType", c), c + "/stageType") != "BOOST")
      r.Fail(c + "/stageType", "must be BOOST");
    const std::string ft = r.String(r.Need(root, "featureType", c), c + "/featureType");
    if (ft == "HAAR") {
      m.type = CascadeFeatureType::kHaar;
    } else if (ft == "LBP") {
      m.type = CascadeFeatureType::kLbp;
    } else {
      r.Fail(c + "/featureType", "must be HAAR or LBP, not '" + ft + "'");
    }
    m.height = r.Int(r.Need(root, "height", c), c + "/height");
    m.width = r.Int(r.Need(root, "width", c), c + "/width");
    const cv::FileNode fp = r.Need(root, "featureParams", c);
    r.Int(r.Need(fp, "maxCatCount", c + "/featureParams"), c + "/featureParams/maxCatCount");
    if (!fp["mode"].empty()) m.params.haar_mode = r.String(fp["mode"], c + "/featureParams/mode");
    const cv::FileNode sp = root["stageParams"];
    if (!sp.empty() && sp.isMap()) {
      const std::string p = c + "/stageParams";
      if (!sp["boostType"].empty())
        m.params.boost_type = r.String(sp["boostType"], p + "/boostType");
      if (!sp["minHitRate"].empty())
        m.params.min_hit_rate = r.Real(sp["minHitRate"], p + "/minHitRate");
      if (!sp["maxFalseAlarm"].empty())
        m.params.max_false_alarm = r.Real(sp["maxFalseAlarm"], p + "/maxFalseAlarm");
      if (!sp["weightTrimRate"].empty())
        m.params.weight_trim_rate = r.Real(sp["weightTrimRate"], p + "/weightTrimRate");
      if (!sp["maxDepth"].empty()) m.params.max_depth = r.Int(sp["maxDepth"], p + "/maxDepth");
      if (!sp["maxWeakCount"].empty())
        m.params.max_weak_count = r.Int(sp["maxWeakCount"], p + "/maxWeakCount");
    }
    const bool lbp = m.type == CascadeFeatureType::kLbp;
    const cv::FileNode stages = r.Seq(root, "stages", c);
    for (size_t s = 0; s < stages.size(); ++s) {
      const std::string path = Item(c + "/stages", s);
      const cv::FileNode st = stages[static_cast<int>(s)];
      CascadeStage stage;
      stage.threshold = r.Real(r.Need(st, "stageThreshold", path), path + "/stageThreshold");
      const cv::FileNode weak = r.Seq(st, "weakClassifiers", path);
      for (size_t t = 0; t < weak.size(); ++t) {
        stage.trees.push_back(
            ReadTree(r, weak[static_cast<int>(t)], Item(path + "/weakClassifiers", t), lbp));
      }
      m.stages.push_back(std::move(stage));
    }
    const cv::FileNode features = r.Seq(root, "features", c);
    for (size_t i = 0; i < features.size(); ++i) {
      const std::string path = Item(c + "/features", i);
      if (lbp) {
        m.lbp.push_back(ReadLbpFeature(r, features[static_cast<int>(i)], path));
      } else {
        m.haar.push_back(ReadHaarFeature(r, features[static_cast<int>(i)], path));
      }
    }
  } catch (const cv::Exception& e) {
    throw CascadeError(name + ": malformed cascade (" + e.err + ")");
  }
  m.Validate(name);
  return m;
}

CascadeModel LoadCascade(const std::filesystem::path& file) {
  std::string xml;
  try {
    xml = ReadFileBytes(file);
  } catch (const std::runtime_error&) {
    throw CascadeError(file.string() + ": cannot read the cascade file");
  }
  if (xml.empty()) throw CascadeError(file.string() + ": empty file");
  return ParseCascade(xml, file.string());
}

std::string CascadeToXml(const CascadeModel& model) {
  model.Validate();
  const bool lbp = model.type == CascadeFeatureType::kLbp;
  // Features in order of first use.
  std::map<int, int> renumber;
  std::vector<int> used;
  for (const CascadeStage& s : model.stages) {
    for (const CascadeTree& t : s.trees) {
      for (const CascadeNode& n : t.nodes) {
        if (renumber.emplace(n.feature, static_cast<int>(used.size())).second)
          used.push_back(n.feature);
      }
    }
  }
  cv::FileStorage fs(".xml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "cascade"
     << "{";
  fs << "stageType"
     << "BOOST";
  fs << "featureType" << FeatureTypeName(model.type);
  fs << "height" << model.height;
  fs << "width" << model.width;
  const CascadeTrainingParams& p = model.params;
  fs << "stageParams"
     << "{"
     << "boostType" << p.boost_type << "minHitRate" << p.min_hit_rate << "maxFalseAlarm"
     << p.max_false_alarm << "weightTrimRate" << p.weight_trim_rate << "maxDepth" << p.max_depth
     << "maxWeakCount" << p.max_weak_count << "}";
  fs << "featureParams"
     << "{"
     << "maxCatCount" << (lbp ? 256 : 0) << "featSize" << 1;
  if (!lbp) fs << "mode" << p.haar_mode;
  fs << "}";
  fs << "stageNum" << static_cast<int>(model.stages.size());
  fs << "stages"
     << "[";
  for (const CascadeStage& s : model.stages) {
    fs << "{"
       << "maxWeakCount" << static_cast<int>(s.trees.size()) << "stageThreshold" << s.threshold
       << "weakClassifiers"
       << "[";
    for (const CascadeTree& t : s.trees) {
      fs << "{"
         << "internalNodes"
         << "[:";
      for (const CascadeNode& n : t.nodes) {
        fs << n.left << n.right << renumber.at(n.feature);
        if (lbp) {
          for (int v : n.subset) fs << v;
        } else {
          fs << n.threshold;
        }
      }
      fs << "]"
         << "leafValues"
         << "[:";
      for (double v : t.leaves) fs << v;
      fs << "]"
         << "}";
    }
    fs << "]"
       << "}";
  }
  fs << "]";
  fs << "features"
     << "[";
  for (int old : used) {
    fs << "{";
    if (lbp) {
      const LbpFeature& f = model.lbp[old];
      fs << "rect"
         << "[:" << f.x << f.y << f.w << f.h << "]";
    } else {
      const HaarFeature& f = model.haar[old];
      fs << "rects"
         << "[";
      for (const HaarRect& r : f.rects) {
        fs << "[:" << r.x << r.y << r.w << r.h << static_cast<double>(r.weight) << "]";
      }
      fs << "]"
         << "tilted" << (f.tilted ? 1 : 0);
    }
    fs << "}";
  }
  fs << "]";
  fs << "}";
  return fs.releaseAndGetString();
}

void SaveCascade(const CascadeModel& model, const std::filesystem::path& file) {
  WriteFileAtomic(file, CascadeToXml(model));
}

CascadeModel MirrorCascade(const CascadeModel& model) {
  CascadeModel m = model;
  const int W = model.width;
  for (size_t fi = 0; fi < m.haar.size(); ++fi) {
    HaarFeature& f = m.haar[fi];
    for (HaarRect& r : f.rects) {
      if (f.tilted) {
        // The 45-degree rectangle's pixels (OpenCV's tilted sums, whose apex lies between
        // two columns) reflect to those of the rectangle at W - x + 1 with sides swapped;
        // one touching the window's left edge has no mirror inside the window.
        if (r.x - r.h < 1)
          throw CascadeError("MirrorCascade: tilted feature " + std::to_string(fi) +
                             " touches the window's left edge: its mirror would leave the "
                             "window (train with --mode BASIC or CORE to mirror)");
        r.x = W - r.x + 1;
        std::swap(r.w, r.h);
      } else {
        r.x = W - r.x - r.w;
      }
    }
  }
  for (LbpFeature& f : m.lbp) f.x = W - f.x - 3 * f.w;
  if (m.type == CascadeFeatureType::kLbp) {
    // Code bits (row, column) of the 3x3 blocks: 128 (0,0), 64 (0,1), 32 (0,2), 16 (1,2),
    // 8 (2,2), 4 (2,1), 2 (2,0), 1 (1,0). Mirroring swaps columns 0 and 2.
    auto mirror_code = [](int c) {
      int out = c & (64 | 4);
      if (c & 128) out |= 32;
      if (c & 32) out |= 128;
      if (c & 16) out |= 1;
      if (c & 1) out |= 16;
      if (c & 8) out |= 2;
      if (c & 2) out |= 8;
      return out;
    };
    for (CascadeStage& st : m.stages) {
      for (CascadeTree& t : st.trees) {
        for (CascadeNode& n : t.nodes) {
          std::array<int, 8> subset{};
          for (int c = 0; c < 256; ++c) {
            if ((n.subset[c >> 5] >> (c & 31)) & 1) {
              const int d = mirror_code(c);
              subset[d >> 5] |= static_cast<int>(1u << (d & 31));
            }
          }
          n.subset = subset;
        }
      }
    }
  }
  return m;
}

}  // namespace mjr::sensor
