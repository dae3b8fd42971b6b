#include "models/omni_mav/params.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace aerocosim::omni_mav {

std::string designName(Design d) { return d == Design::PJD1 ? "PJD1" : "PJD2"; }

bool parseDesign(const std::string& text, Design& out) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::toupper(ch); });
  if (t == "PJD1" || t == "1") {
    out = Design::PJD1;
    return true;
  }
  if (t == "PJD2" || t == "2") {
    out = Design::PJD2;
    return true;
  }
  return false;
}

Eigen::Vector3d Params::jointCentre(int i) const {
  const double h = 0.5 * a;
  switch (i) {
    case 2:
      return {-h, +h, 0.0};
    case 3:
      return {+h, +h, 0.0};
    case 4:
      return {+h, -h, 0.0};
    case 5:
      return {-h, -h, 0.0};
  }
  return Eigen::Vector3d::Constant(std::nan(""));
}

Params nominalParams(Design design) {
  Params p;
  p.design = design;
  return p;
}

}  // namespace aerocosim::omni_mav
