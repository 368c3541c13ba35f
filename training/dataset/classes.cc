#include "training/dataset/classes.h"

namespace mjr::training {

const std::vector<ClassSpec>& ClassTable() {
  // name, object class, source, yaw bin, aspect w:h, sample w x h (dissertation 5.2.3),
  // how the training box fits.
  static const std::vector<ClassSpec> table = {
      {"face_frontal", "victim", ClassSource::kHeadUpright, -20, 20, 1, 1, 20, 20},
      {"face_left", "victim", ClassSource::kHeadUpright, 60, 120, 1, 1, 20, 20},
      {"face_right", "victim", ClassSource::kHeadUpright, -120, -60, 1, 1, 20, 20},
      {"face_lying", "victim", ClassSource::kHeadLying, -180, 180, 1, 1, 20, 20},
      {"hand", "victim", ClassSource::kHandPart, -180, 180, 1, 1, 20, 20},
      {"chair", "chair", ClassSource::kInstance, -180, 180, 2, 3, 20, 30},
      {"plant", "plant", ClassSource::kInstance, -180, 180, 3, 4, 15, 20, BoxFit::kKeepHeight},
      {"victim", "victim", ClassSource::kInstance, -180, 180, 1, 1, 24, 24},
  };
  return table;
}

int ClassIndex(const std::string& name) {
  const auto& t = ClassTable();
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::string ClassNames() {
  std::string s;
  for (const auto& c : ClassTable()) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

}  // namespace mjr::training
