#include "models/pvtol_arm/pvtol_arm_params.h"

#include <algorithm>
#include <cctype>

namespace aerocosim {

bool isElastic(PvtolCase c) { return c == PvtolCase::EG || c == PvtolCase::EC; }
bool isCoinciding(PvtolCase c) { return c == PvtolCase::RC || c == PvtolCase::EC; }

std::string caseName(PvtolCase c) {
  switch (c) {
    case PvtolCase::RG: return "RG";
    case PvtolCase::RC: return "RC";
    case PvtolCase::EG: return "EG";
    case PvtolCase::EC: return "EC";
  }
  return "?";
}

bool parseCase(const std::string& text, PvtolCase& out) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::toupper(ch); });
  for (PvtolCase c : {PvtolCase::RG, PvtolCase::RC, PvtolCase::EG, PvtolCase::EC}) {
    if (t == caseName(c)) {
      out = c;
      return true;
    }
  }
  return false;
}

PvtolArmParams nominalParams(PvtolCase c) {
  PvtolArmParams p;
  p.joint = isElastic(c) ? JointType::Elastic : JointType::Rigid;
  p.d1 = isCoinciding(c) ? Eigen::Vector2d(0.0, 0.0) : Eigen::Vector2d(0.04, 0.04);
  return p;
}

}  // namespace aerocosim
