#include "common/option_error.h"

#include <cmath>
#include <sstream>

namespace mjr {

void RequireWithin(const std::string& field, double v, double lo, double hi) {
  if (std::isfinite(v) && v >= lo && v <= hi) return;
  std::ostringstream value, range;
  value << v;
  range << "must be within [" << lo << ", " << hi << "]";
  throw OptionError(field, value.str(), range.str());
}

}  // namespace mjr
