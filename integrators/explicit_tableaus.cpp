#include "integrators/explicit_tableaus.h"

namespace aerocosim {

// The coefficients are written as the fractions of the papers; the compiler rounds each
// quotient correctly, as ARKODE's RCONST(p)/RCONST(q) does at run time.

const ExplicitTableau& fehlberg13_7_8() {
  static const ExplicitTableau t = [] {
    ExplicitTableau f{"erk8", 13};
    f.last_stage_starts_next_step = true;
    auto& A = f.A;
    A[1][0] = 2.0 / 27.0;
    A[2][0] = 1.0 / 36.0;
    A[2][1] = 1.0 / 12.0;
    A[3][0] = 1.0 / 24.0;
    A[3][2] = 1.0 / 8.0;
    A[4][0] = 5.0 / 12.0;
    A[4][2] = -25.0 / 16.0;
    A[4][3] = 25.0 / 16.0;
    A[5][0] = 1.0 / 20.0;
    A[5][3] = 1.0 / 4.0;
    A[5][4] = 1.0 / 5.0;
    A[6][0] = -25.0 / 108.0;
    A[6][3] = 125.0 / 108.0;
    A[6][4] = -65.0 / 27.0;
    A[6][5] = 125.0 / 54.0;
    A[7][0] = 31.0 / 300.0;
    A[7][4] = 61.0 / 225.0;
    A[7][5] = -2.0 / 9.0;
    A[7][6] = 13.0 / 900.0;
    A[8][0] = 2.0;
    A[8][3] = -53.0 / 6.0;
    A[8][4] = 704.0 / 45.0;
    A[8][5] = -107.0 / 9.0;
    A[8][6] = 67.0 / 90.0;
    A[8][7] = 3.0;
    A[9][0] = -91.0 / 108.0;
    A[9][3] = 23.0 / 108.0;
    A[9][4] = -976.0 / 135.0;
    A[9][5] = 311.0 / 54.0;
    A[9][6] = -19.0 / 60.0;
    A[9][7] = 17.0 / 6.0;
    A[9][8] = -1.0 / 12.0;
    A[10][0] = 2383.0 / 4100.0;
    A[10][3] = -341.0 / 164.0;
    A[10][4] = 4496.0 / 1025.0;
    A[10][5] = -301.0 / 82.0;
    A[10][6] = 2133.0 / 4100.0;
    A[10][7] = 45.0 / 82.0;
    A[10][8] = 45.0 / 164.0;
    A[10][9] = 18.0 / 41.0;
    A[11][0] = 3.0 / 205.0;
    A[11][5] = -6.0 / 41.0;
    A[11][6] = -3.0 / 205.0;
    A[11][7] = -3.0 / 41.0;
    A[11][8] = 3.0 / 41.0;
    A[11][9] = 6.0 / 41.0;
    A[12][0] = -1777.0 / 4100.0;
    A[12][3] = -341.0 / 164.0;
    A[12][4] = 4496.0 / 1025.0;
    A[12][5] = -289.0 / 82.0;
    A[12][6] = 2193.0 / 4100.0;
    A[12][7] = 51.0 / 82.0;
    A[12][8] = 33.0 / 164.0;
    A[12][9] = 12.0 / 41.0;
    A[12][11] = 1.0;
    f.b = {0.0,        0.0,         0.0,         0.0, 0.0,          34.0 / 105.0, 9.0 / 35.0,
           9.0 / 35.0, 9.0 / 280.0, 9.0 / 280.0, 0.0, 41.0 / 840.0, 41.0 / 840.0};
    f.c = {0.0,       2.0 / 27.0, 1.0 / 9.0, 1.0 / 6.0, 5.0 / 12.0, 1.0 / 2.0, 5.0 / 6.0,
           1.0 / 6.0, 2.0 / 3.0,  1.0 / 3.0, 1.0,       0.0,        1.0};
    return f;
  }();
  return t;
}

const ExplicitTableau& zonneveld5_3_4() {
  static const ExplicitTableau t = [] {
    ExplicitTableau z{"erk4", 5};
    z.A[1][0] = 0.5;
    z.A[2][1] = 0.5;
    z.A[3][2] = 1.0;
    z.A[4][0] = 5.0 / 32.0;
    z.A[4][1] = 7.0 / 32.0;
    z.A[4][2] = 13.0 / 32.0;
    z.A[4][3] = -1.0 / 32.0;
    z.b = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0, 0.0};
    z.c = {0.0, 0.5, 0.5, 1.0, 0.75};
    return z;
  }();
  return t;
}

const ExplicitTableau& butcher7_6() {
  static const ExplicitTableau t = [] {
    ExplicitTableau r{"rk6", 7};
    auto& A = r.A;
    A[1][0] = 1.0 / 3.0;
    A[2][1] = 2.0 / 3.0;
    A[3][0] = 1.0 / 12.0;
    A[3][1] = 1.0 / 3.0;
    A[3][2] = -1.0 / 12.0;
    A[4][0] = -1.0 / 16.0;
    A[4][1] = 9.0 / 8.0;
    A[4][2] = -3.0 / 16.0;
    A[4][3] = -3.0 / 8.0;
    A[5][1] = 9.0 / 8.0;
    A[5][2] = -3.0 / 8.0;
    A[5][3] = -3.0 / 4.0;
    A[5][4] = 1.0 / 2.0;
    A[6][0] = 9.0 / 44.0;
    A[6][1] = -9.0 / 11.0;
    A[6][2] = 63.0 / 44.0;
    A[6][3] = 18.0 / 11.0;
    A[6][5] = -16.0 / 11.0;
    r.b = {11.0 / 120.0, 0.0, 27.0 / 40.0, 27.0 / 40.0, -4.0 / 15.0, -4.0 / 15.0, 11.0 / 120.0};
    r.c = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0, 1.0 / 2.0, 1.0 / 2.0, 1.0};
    return r;
  }();
  return t;
}

const ExplicitTableau* explicitTableauOf(IntegrationMethod method) {
  switch (method) {
    case IntegrationMethod::Erk8:
      return &fehlberg13_7_8();
    case IntegrationMethod::Erk4:
      return &zonneveld5_3_4();
    case IntegrationMethod::Rk6:
      return &butcher7_6();
    case IntegrationMethod::Cvode:
      return nullptr;
  }
  return nullptr;
}

}  // namespace aerocosim
