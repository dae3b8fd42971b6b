# What the omni MAV paper reports, figure by figure and table by table, and the runs that answer
# it: the input of `aerocosim reproduce omni` (docs/reproduce.md). Every value under `paper:` is
# the paper's, with its source; every verdict is computed from the runs. Causes: docs/reproduction.md.
paper:
  title: "Exploring a New Design Paradigm for Omnidirectional MAVs for Minimal Actuation and Internal Force Elimination: Theoretical Framework and Control"
  authors: "A. Ali, C. Gabellieri, A. Franchi"
  identifier: "preprint"
  items: [Fig. 1, Fig. 2, Fig. 3, Fig. 4, Fig. 5, Fig. 6, Fig. 7, Table I, Table II]

experiments:
  # Sec. V as printed: K_I = 60, no disturbance observer.
  - {name: pjd1_paper, scenario: omni_pjd1_paper, expect_lost: true, quick: {set: {duration_s: 12}}}
  - {name: pjd2_paper, scenario: omni_pjd2_paper, expect_lost: true, quick: {set: {duration_s: 12}}}
  # The paper's controller on the nominal plant (the mismatch is what loses it).
  - {name: pjd2_paper_nominal, scenario: omni_pjd2_paper, set: {vehicle.deviations.enabled: false}, quick: {set: {duration_s: 12}}}
  # Ours: K_I = 15 and the disturbance observer.
  # Whole even when quick (5 s each): the 60 deg phase's thrust is what Fig. 5 compares.
  - {name: pjd1, scenario: omni_pjd1}
  - {name: pjd2, scenario: omni_pjd2}
  - {name: zero_dynamics, scenario: omni_zero_dynamics, quick: {set: {duration_s: 10}}}
  # PJD2's equilibrium at 60 deg, beside PJD1's design curves.
  - {name: pjd2_equilibrium_60, probe: [model, omni_mav, equilibrium, --design, PJD2, --rpy, "0,60,0", --json]}

rows:
  - {item: Fig. 1, verdict: not applicable, why: "a sketch of the concept"}
  - {item: Fig. 2, verdict: not applicable, why: "a sketch of PJD2's pulley-belt-spring joint"}
  - {item: Fig. 7, verdict: not applicable, why: "a sketch of a possible implementation"}
  - {item: Table I, verdict: not applicable, why: "definitions and formulas"}
  - {item: Table II, verdict: not applicable, why: "the plant parameters: the scenarios' inputs"}

  - item: Fig. 3
    claim: "PJD1 converges to both set-points with the printed gains (K_I = 60), +5 % parameters and the input noise (Sec. V)"
    check: {kind: tracked, runs: [pjd1_paper], metric: /final_position_error_m, max: 0.01, unit: m}
    cause: "the +5 % mismatch with the Sec. V start excites K_I = 60's lightly damped pair: docs/reproduction.md, omni MAV paper"
  - item: Fig. 3
    claim: "PJD2 ... (Sec. V)"
    check: {kind: tracked, runs: [pjd2_paper], metric: /final_position_error_m, max: 0.01, unit: m}
    cause: "the +5 % mismatch with the Sec. V start excites K_I = 60's lightly damped pair: docs/reproduction.md, omni MAV paper"
  - item: Fig. 3
    claim: "PJD2 converges with the printed gains, on the nominal plant"
    check: {kind: tracked, runs: [pjd2_paper_nominal], metric: /phases/0/position_error_m, max: 0.05, unit: m}
  - item: Fig. 3
    claim: "both designs converge to both set-points (ours: K_I = 15 and a disturbance observer)"
    check: {kind: tracked, runs: [pjd1, pjd2], metric: /final_position_error_m, max: 0.01, unit: m}
  - item: Fig. 4
    claim: "the zero dynamics converge: the pendula come back to the vertical (Sec. V)"
    check: {kind: tracked, runs: [zero_dynamics], metric: /phases/0/steady_propeller_tilt_rad, max: 0.05, unit: rad}
  - item: Fig. 5
    claim: "PJD1's total thrust at the 60 deg attitude is about 2 % over the minimum (Sec. V)"
    check: {kind: value, run: pjd1, metric: /phases/1/thrust_ratio, paper: 1.02, tolerance: 0.002, absolute: true, unit: "sum f / m_tot g"}
    cause: "the model's own equilibrium there needs 1.58 % (aerocosim model omni_mav equilibrium --design PJD1 --rpy 0,60,0), the +5 % plant 1.56 %: the paper's 'about 2 %' rounds it up"
  - item: Fig. 5
    claim: "PJD2's total thrust is the minimum: no internal force at the equilibrium (Proposition 1)"
    check: {kind: value, run: pjd2, metric: /phases/1/thrust_ratio, paper: 1.0, tolerance: 0.001, absolute: true, unit: "sum f / m_tot g"}
  - item: Fig. 6
    claim: "the input noise states beta of (27), l = 0.1, k = 45"
    verdict: not applicable
    why: "an input of the runs (vehicle.actuator_noise), not a result"

# Beyond the paper: its conclusion says PJD1's internal force can be made small by the design of
# the links. PJD1's equilibrium (aerocosim model omni_mav equilibrium, statics: the inertias do
# not enter) against the pendulum's length c and its mass m_p, the rest of Table II kept.
curves:
  - name: pjd1_thrust_excess_vs_c
    title: "PJD1: thrust excess at its equilibrium against the pendulum length c"
    note: "Each propeller's drag torque k f tilts its pendulum until gravity's torque m_p g c sin(q) balances it; the tilted thrusts cancel in part (internal force). Table II has c = 0.25 m. Below some c the equilibrium branch folds: no equilibrium at that attitude (the reason is given)."
    x: {label: "c, joint centre to pendulum CoM", unit: m, values: [0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.75, 1.0]}
    y: {label: "thrust excess, sum f / (m_tot g) - 1", unit: "%", log: true}
    series:
      - {name: pitch60, title: "base pitched 60 deg", probe: [model, omni_mav, equilibrium, --design, PJD1, --rpy, "0,60,0", --param, "c={x}", --json],
         metric: /internal_force_excess, scale: 100, ok: /exists, why_not: [/reason]}
      - {name: pitch45, title: "45 deg", probe: [model, omni_mav, equilibrium, --design, PJD1, --rpy, "0,45,0", --param, "c={x}", --json],
         metric: /internal_force_excess, scale: 100, ok: /exists, why_not: [/reason]}
      - {name: pitch30, title: "30 deg", probe: [model, omni_mav, equilibrium, --design, PJD1, --rpy, "0,30,0", --param, "c={x}", --json],
         metric: /internal_force_excess, scale: 100, ok: /exists, why_not: [/reason]}
    lines:
      - {title: "PJD2 at 60 deg (Proposition 1)", experiment: pjd2_equilibrium_60, metric: /internal_force_excess, scale: 100}
  - name: pjd1_internal_force_vs_mp
    title: "PJD1: internal force at its equilibrium against the pendulum mass m_p"
    note: "A heavier pendulum tilts less under the same drag torque but adds to the weight the thrusts carry: the internal force in newtons, sum f - m_tot g. Table II has m_p = 0.5 kg."
    x: {label: "m_p, each pendulum link", unit: kg, values: [0.25, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0]}
    y: {label: "internal force, sum f - m_tot g", unit: N}
    series:
      - {name: pitch60, title: "base pitched 60 deg", probe: [model, omni_mav, equilibrium, --design, PJD1, --rpy, "0,60,0", --param, "m_p={x}", --json],
         metric: /internal_force_n, ok: /exists, why_not: [/reason]}
      - {name: pitch45, title: "45 deg", probe: [model, omni_mav, equilibrium, --design, PJD1, --rpy, "0,45,0", --param, "m_p={x}", --json],
         metric: /internal_force_n, ok: /exists, why_not: [/reason]}
