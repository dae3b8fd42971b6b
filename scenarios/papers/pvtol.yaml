# What the PVTOL paper reports, figure by figure and table by table, and the runs that answer it:
# the input of `aerocosim reproduce pvtol` (docs/reproduce.md). Every value under `paper:` is the
# paper's, with its source; every verdict is computed from the runs. Causes: docs/reproduction.md.
paper:
  title: "PVTOL Aerial Manipulators with a Rigid or an Elastic Joint: Analysis, Control, and Comparison"
  authors: "B. Yüksel, A. Franchi"
  identifier: "HAL hal-01388462 (2016)"
  items: [Fig. 1, Fig. 2, Fig. 3, Fig. 4, Fig. 5, Fig. 6, Fig. 7, Fig. 8, Fig. 9,
          Table I, Table II, Table III, Table IV, Table V, Table VI]

experiments:
  - {name: rc_tracking, scenario: rc_tracking, seeds: [1, 2, 3, 4, 5, 6, 7, 8], quick: {seeds: [7, 8]}}
  - {name: ec_tracking, scenario: ec_tracking, seeds: [1, 2, 3, 4, 5, 6, 7, 8], quick: {seeds: [7, 8]}}
  - {name: rc_on_rg, scenario: rc_on_rg_tracking}
  - {name: ec_on_eg, scenario: ec_on_eg_tracking}
  - {name: rc_grasp, scenario: rc_grasp}
  - {name: rc_grasp_unknown, scenario: rc_grasp, set: {vehicle.grasp.controller_knows_mass: false}}
  - {name: ec_grasp_soft, scenario: ec_grasp_soft}
  - {name: ec_grasp_stiff, scenario: ec_grasp_stiff}
  # The tracking runs' theta12 poles (10 rad/s) instead of the EC grasp scenarios' 4: the soft spring is lost.
  - {name: ec_grasp_soft_10, scenario: ec_grasp_soft, set: {vehicle.controller.theta12.pole_radps: 10}, expect_lost: true}
  - {name: ec_grasp_stiff_10, scenario: ec_grasp_stiff, set: {vehicle.controller.theta12.pole_radps: 10}, expect_lost: true}
  - {name: rc_swing_0.01, scenario: rc_swing, set: {"vehicle.trajectory.sines[0].amplitude": 0.01}}
  - {name: rc_swing_0.03, scenario: rc_swing}
  - {name: ec_swing_0.01, scenario: ec_swing, set: {"vehicle.trajectory.sines[0].amplitude": 0.01}}
  - {name: ec_swing_0.03, scenario: ec_swing}
  - {name: rc_throw, scenario: rc_throw}
  - {name: ec_throw, scenario: ec_throw}
  # The paper's own throw problem (97)-(100), solved by `aerocosim plan throw --horizon release`.
  - {name: rc_release_plan, plan: ../plans/papers_problem/rc_point_held.plan.json}
  - {name: ec8_release_plan, plan: ../plans/papers_problem/ec8_point_held.plan.json}
  - {name: rc_release_plan_100g, plan: ../plans/papers_problem/rc_100g_held.plan.json}
  # The rigid arm's plan (our problem), the line beside the design curve.
  - {name: rc_throw_plan, plan: ../plans/rc_throw.json}
  - {name: rc_throw_seeds, scenario: rc_throw, seeds: [5, 6, 7, 8], quick: {seeds: [7]}}
  # The same without --hold-altitude: J_z of (99) alone keeps z_m near z_m*.
  - {name: rc_release_plan_free, plan: ../plans/papers_problem/rc_point_free.plan.json}
  - {name: ec8_release_plan_free, plan: ../plans/papers_problem/ec8_point_free.plan.json}

rows:
  - {item: Fig. 1, verdict: not applicable, why: "a sketch of the robot"}
  - {item: Fig. 2, verdict: not applicable, why: "a sketch of the rigid-joint arm at the CoM"}
  - {item: Fig. 3, verdict: not applicable, why: "a sketch of the elastic joint"}
  - {item: Fig. 4, verdict: not applicable, why: "sketches of d1 != 0 and of the grasp; their runs are Fig. 5's and Fig. 6's"}
  - {item: Table I, verdict: not applicable, why: "the four cases, as the scenarios' vehicle.case"}
  - {item: Table II, verdict: not applicable, why: "structural properties, checked by the model tests, not by runs"}
  - {item: Table III, verdict: not applicable, why: "the nominal parameters: the scenarios' inputs"}
  - {item: Table IV, verdict: not applicable, why: "deviations and noise: the scenarios' inputs"}
  - {item: Table V, verdict: not applicable, why: "the throw's bounds: the planner's inputs"}
  - {item: Fig. 8, verdict: not applicable, why: "a sketch of the throw"}

  - item: Fig. 5
    claim: "the controllers work well with noise, parameter uncertainty and under-sampling (Sec. VIII-B)"
    check: {kind: tracked, runs: [rc_tracking, ec_tracking], metric: /rms_error/p_m, max: 0.05, unit: m}
  - item: Fig. 5
    claim: "the control effort of the elastic-joint arm is larger than the rigid one's (Sec. VIII-B, consideration 3)"
    check: {kind: order, a: rc_tracking, b: ec_tracking, metric: /effort/tau, better: lower, paper_better: a, unit: "N^2 m^2 s"}
  - item: Fig. 5
    claim: "the RC and EC controllers keep the generic cases RG and EG stable for a bounded d1 != 0 (Sec. VIII-B)"
    check: {kind: tracked, runs: [rc_on_rg, ec_on_eg], metric: /rms_error/p_m, max: 0.1, unit: m}

  - item: Fig. 6
    claim: "with the grasped mass unknown the deviation is higher for all the flat outputs (Sec. VIII-C1)"
    check: {kind: order, a: rc_grasp, b: rc_grasp_unknown, metric: /rms_error/x_m, better: lower, paper_better: a, unit: m}
  - item: Fig. 6
    claim: "... z_m"
    check: {kind: order, a: rc_grasp, b: rc_grasp_unknown, metric: /rms_error/z_m, better: lower, paper_better: a, unit: m}
  - item: Fig. 6
    claim: "... theta12"
    check: {kind: order, a: rc_grasp, b: rc_grasp_unknown, metric: /rms_error/theta12, better: lower, paper_better: a, unit: rad}

  - item: Fig. 7
    claim: "for the low (k_e 8) and the high (k_e 30) stiffness the tracking of the flat outputs is very close (Sec. VIII-C2)"
    check: {kind: close, a: ec_grasp_soft, b: ec_grasp_stiff, metric: /rms_error/p_m, tolerance: 0.25, unit: m}
    cause: "the EC grasp scenarios' theta12 poles (4 rad/s): docs/reproduction.md, grasping with the elastic joint"
  - item: Fig. 7
    claim: "using the high stiffness joint mitigates the control effort (Sec. VIII-C2)"
    check: {kind: order, a: ec_grasp_soft, b: ec_grasp_stiff, metric: /effort/tau, better: lower, paper_better: b, unit: "N^2 m^2 s"}
    cause: "the EC grasp scenarios' theta12 poles (4 rad/s): docs/reproduction.md, grasping with the elastic joint"
  - item: Fig. 7
    claim: "the same, at the tracking runs' theta12 poles (10 rad/s): the stiff spring keeps the vehicle, the soft one does not"
    check: {kind: order, a: ec_grasp_soft_10, b: ec_grasp_stiff_10, metric: /verdict/status, better: tracked, paper_better: b}
  - item: Fig. 7
    claim: "the control effort is much more for Case EC than for Case RC (Sec. VIII-C2)"
    check: {kind: order, a: rc_grasp, b: ec_grasp_stiff, metric: /effort/tau, better: lower, paper_better: a, unit: "N^2 m^2 s"}

  - item: Fig. 9
    claim: "the thrown object hits the ground about 188 cm away from the end effector, Case RC (its problem (97)-(100), ending at t_L)"
    check: {kind: value, run: rc_release_plan, metric: /distance_past_ee_m, paper: 1.88, tolerance: 0.1, unit: m}
  - item: Fig. 9
    claim: "... about 209 cm, Case EC (its problem, k_e = 8)"
    check: {kind: value, run: ec8_release_plan, metric: /distance_past_ee_m, paper: 2.09, tolerance: 0.1, unit: m}
  - item: Fig. 9
    claim: "... 188 cm, Case RC (its problem, carrying a 0.1 kg object to t_L)"
    check: {kind: value, run: rc_release_plan_100g, metric: /distance_past_ee_m, paper: 1.88, tolerance: 0.1, unit: m}
  - item: Fig. 9
    claim: "... 188 cm 'while keeping the PVTOL at the desired altitude', Case RC: its problem as printed, J_z penalising the altitude"
    check: {kind: value, run: rc_release_plan_free, metric: /distance_past_ee_m, paper: 1.88, tolerance: 0.1, unit: m}
    cause: "J_z cannot hold the altitude against J_d = d^2: the optimum climbs to the workspace bound z_m = -1.5 m and throws upwards (vz_e = -2.7 m/s); docs/throw.md"
  - item: Fig. 9
    claim: "... 209 cm, Case EC: its problem as printed"
    check: {kind: value, run: ec8_release_plan_free, metric: /distance_past_ee_m, paper: 2.09, tolerance: 0.1, unit: m}
    cause: "J_z cannot hold the altitude against J_d = d^2: the optimum climbs to the workspace bound and throws upwards (vz_e = -3.0 m/s); docs/throw.md"
  - item: Fig. 9
    claim: "... 188 cm, Case RC, flown: our problem (to rest after the release, a 0.1 kg object), Table IV conditions"
    check: {kind: value, run: rc_throw, metric: /throw_distance_m, paper: 1.88, tolerance: 0.1, unit: m}
    cause: "our plan must come to rest after the release within the bounds; the paper's optimum releases at the bounds, still accelerating: docs/throw.md"
  - item: Fig. 9
    claim: "... 209 cm, Case EC, flown (our problem, k_e = 8)"
    check: {kind: value, run: ec_throw, metric: /throw_distance_m, paper: 2.09, tolerance: 0.1, unit: m}
    cause: "our plan must come to rest after the release within the bounds: docs/throw.md"
  - item: Fig. 9
    claim: "Case EC achieves a higher throwing distance than Case RC (Sec. VIII-D)"
    check: {kind: order, a: rc_throw, b: ec_throw, metric: /throw_distance_m, better: higher, paper_better: b, unit: m}

  - item: Table VI
    claim: "trajectory tracking: the rigid joint is more suitable (by the tracking error)"
    check: {kind: order, a: rc_tracking, b: ec_tracking, metric: /rms_error/p_m, better: lower, paper_better: a, unit: m}
  - item: Table VI
    claim: "trajectory tracking: ... (by the effort of u_r)"
    check: {kind: order, a: rc_tracking, b: ec_tracking, metric: /effort/u_r, better: lower, paper_better: a, tie: 0.02, unit: "N^2 m^2 s"}
    cause: "a tie: the two designs' u_r effort differs by 1.7 %, well within the spread over the seeds (2.6 to 3.7)"
  - item: Table VI
    claim: "aerial grasping: the rigid joint is more suitable (by the tracking error)"
    check: {kind: order, a: rc_grasp, b: ec_grasp_stiff, metric: /rms_error/p_m, better: lower, paper_better: a, unit: m}
  - item: Table VI
    claim: "link velocity amplification: the elastic joint is more suitable (the peak link rate with no input saturated)"
    check: {kind: order, a: [rc_swing_0.01, rc_swing_0.03], b: [ec_swing_0.01, ec_swing_0.03], metric: /peak_rate/link, better: higher, paper_better: b, within_limits: true, unit: rad/s}
  - item: Table VI
    claim: "aerial throwing: the elastic joint is more suitable (the distance flown)"
    check: {kind: order, a: rc_throw, b: ec_throw, metric: /throw_distance_m, better: higher, paper_better: b, unit: m}

# Beyond the paper: the throw against the spring's stiffness. Each k_e planned by
#   aerocosim plan throw --case EC --ke K --hold-altitude --out DIR
# (our problem: to rest after the release, a 0.1 kg object; DIR/plan.json and DIR/trajectory.json
# are scenarios/plans/ke_curve/ec_keK.plan.json and ec_keK.json), and flown as ec_throw is.
curves:
  - name: throw_vs_ke
    title: "Throw distance d_f against the spring stiffness k_e (EC), with the rigid arm (RC)"
    note: "Where IPOPT does not solve a k_e the cell names how it stopped and the quantity over its bound at its last iterate (the bound that binds); that k_e is not flown."
    x: {label: "k_e", unit: Nm/rad, values: [3, 5, 6, 8, 10, 12, 15, 20, 30, 50, 100], log: true}
    y: {label: "d_f, past the end effector at the release", unit: m}
    series:
      - {name: planned, title: "EC, planned", plan: "../plans/ke_curve/ec_ke{x}.plan.json", metric: /distance_past_ee_m,
         ok: /succeeded, why_not: [/status, /max_violation_quantity, /max_violation]}
      - {name: flown, title: "EC, flown (4 seeds)", scenario: ec_throw, where: planned,
         set: {vehicle.params.ke: "{x}", vehicle.throw.plan: "{paper_dir}/../plans/ke_curve/ec_ke{x}.json"},
         seeds: [5, 6, 7, 8], quick: {seeds: [7]}, metric: /throw_distance_m}
    lines:
      - {title: "RC, planned", experiment: rc_throw_plan, metric: /planned_distance_past_ee_m}
      - {title: "RC, flown (4 seeds)", experiment: rc_throw_seeds, metric: /throw_distance_m}
