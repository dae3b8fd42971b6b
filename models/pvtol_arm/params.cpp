#include "models/pvtol_arm/params.h"

#include <algorithm>
#include <cctype>

namespace aerocosim::pvtol_arm {

bool isElastic(Case c) { return c == Case::EG || c == Case::EC; }
bool isCoinciding(Case c) { return c == Case::RC || c == Case::EC; }

std::string caseName(Case c) {
  switch (c) {
    case Case::RG:
      return "RG";
    case Case::RC:
      return "RC";
    case Case::EG:
      return "EG";
    case Case::EC:
      return "EC";
  }
  return "?";
}

bool parseCase(const std::string& text, Case& out) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::toupper(ch); });
  for (Case c : {Case::RG, Case::RC, Case::EG, Case::EC}) {
    if (t == caseName(c)) {
      out = c;
      return true;
    }
  }
  return false;
}

Params nominalParams(Case c) {
  Params p;
  p.joint = isElastic(c) ? JointType::Elastic : JointType::Rigid;
  p.d1 = isCoinciding(c) ? Eigen::Vector2d(0.0, 0.0) : Eigen::Vector2d(0.04, 0.04);
  return p;
}

}  // namespace aerocosim::pvtol_arm
