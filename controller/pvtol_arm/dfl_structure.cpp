#include "controller/pvtol_arm/dfl_structure.h"

namespace aerocosim::pvtol_arm {

DflStructure dflStructure(Case c) {
  DflStructure s;
  s.model_case = c;
  switch (c) {
    case Case::RC:
      s.integrators = {2, 0, 2};
      s.relative_degree = {4, 4, 4};
      break;
    case Case::EC:
      s.integrators = {2, 0, 0};
      s.relative_degree = {4, 4, 4};
      break;
    case Case::RG:
      s.integrators = {2, 0, 0};
      s.relative_degree = {4, 4, 2};
      s.com_output = true;
      break;
    case Case::EG:
      s.integrators = {4, 0, 0};
      s.relative_degree = {6, 6, 4};
      s.compensator = true;
      s.com_output = true;
      break;
  }
  return s;
}

}  // namespace aerocosim::pvtol_arm
