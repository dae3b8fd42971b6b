#include "models/omni_mav/omni_mav_params.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace aerocosim::omni {

std::string designName(OmniDesign d) { return d == OmniDesign::PJD1 ? "PJD1" : "PJD2"; }

bool parseDesign(const std::string& text, OmniDesign& out) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::toupper(ch); });
  if (t == "PJD1" || t == "1") {
    out = OmniDesign::PJD1;
    return true;
  }
  if (t == "PJD2" || t == "2") {
    out = OmniDesign::PJD2;
    return true;
  }
  return false;
}

Eigen::Vector3d OmniMavParams::jointCentre(int i) const {
  const double h = 0.5 * a;
  switch (i) {
    case 2: return {-h, +h, 0.0};
    case 3: return {+h, +h, 0.0};
    case 4: return {+h, -h, 0.0};
    case 5: return {-h, -h, 0.0};
  }
  return Eigen::Vector3d::Constant(std::nan(""));
}

OmniMavParams nominalOmniParams(OmniDesign design) {
  OmniMavParams p;
  p.design = design;
  return p;
}

}  // namespace aerocosim::omni
