# The comparisons `mlsweep reproduce` writes when their sweeps are in the report (by the
# ids of the spec files): algorithm comparisons setting by setting and best against best
# (thesis figures 4.9 and 4.17, and ours), and learning curves of the best configurations
# (figures 4.10 and 4.18). A comparison of fewer sweeps is written only where no fuller one
# with all of them is.
comparisons:
  - title: "Cart pole: multilevel (truncated, clipped) vs single-level (thesis fig. 4.9)"
    sweeps: [cp-low-step-truncated, cp-low-step-clipped, cp-single]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car: multilevel (clipped, truncated) vs single-level (thesis fig. 4.17)"
    sweeps: [mc-low-step-clipped, mc-low-step-truncated, mc-single]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car: multilevel (clipped) vs single-level (thesis fig. 4.17, without the truncated sweep)"
    sweeps: [mc-low-step-clipped, mc-single]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car: double actor-critic (not run by the thesis) vs CATV (clipped) vs single-level"
    sweeps: [mc-double-ac, mc-low-step-clipped, mc-single]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car, every start at -0.5 (as the thesis' code): multilevel (clipped) vs single-level"
    sweeps: [mc-low-step-clipped-fixed-start, mc-single-fixed-start]
    settings: [alpha_w, alpha_theta]
  - title: "Cart pole: multilevel with a stable type-level critic (alpha_w_hat 1e-4) vs single-level"
    sweeps: [cp-low-step-stable-type-critic, cp-single]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car CATV: the greedy type of the thesis' code (always backward) vs the argmax"
    sweeps: [mc-epsilon-thesis-greedy, mc-epsilon]
    settings: [epsilon]
  - title: "Mountain car CATV, clipped: the greedy type of the thesis' code vs the argmax"
    sweeps: [mc-low-step-clipped-thesis-greedy, mc-low-step-clipped]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car CATV, truncated: the greedy type of the thesis' code vs the argmax"
    sweeps: [mc-low-step-truncated-thesis-greedy, mc-low-step-truncated]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car, the thesis' greedy type: multilevel (clipped, truncated) vs single-level (as fig. 4.17)"
    sweeps: [mc-low-step-clipped-thesis-greedy, mc-low-step-truncated-thesis-greedy, mc-single]
    settings: [alpha_w, alpha_theta]
  # beyond the thesis (specs/next): its comparison protocol on two new problems, and the
  # type choosers its conclusion proposes beside its own
  - title: "Pendulum: multilevel (CATV clipped, truncated; double actor-critic) vs single-level"
    sweeps: [pd-catv-clipped, pd-catv-truncated, pd-double-ac, pd-single]
    settings: [alpha_w, alpha_theta]
  - title: "Acrobot: multilevel (CATV clipped, truncated; double actor-critic) vs single-level"
    sweeps: [acro-catv-clipped, acro-catv-truncated, acro-double-ac, acro-single]
    settings: [alpha_w, alpha_theta]
  - title: "Cart pole, double actor-critic: one critic for both levels vs the type level's own critic"
    sweeps: [cp-low-step-shared-critic, cp-low-step-clipped]
    settings: [alpha_w, alpha_theta]
  - title: "Cart pole, CATV: SARSA over types vs the greedy target"
    sweeps: [cp-low-step-catv-chosen, cp-low-step-catv]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car, CATV clipped: SARSA over types vs the greedy target"
    sweeps: [mc-low-step-clipped-chosen, mc-low-step-clipped]
    settings: [alpha_w, alpha_theta]
  - title: "Mountain car, double actor-critic: one critic for both levels vs the type level's own critic"
    sweeps: [mc-double-ac-shared-critic, mc-double-ac]
    settings: [alpha_w, alpha_theta]
  - title: "Pendulum, CATV clipped: SARSA over types vs the greedy target"
    sweeps: [pd-catv-clipped-chosen, pd-catv-clipped]
    settings: [alpha_w, alpha_theta]
  - title: "Pendulum, CATV clipped with SARSA over types vs single-level"
    sweeps: [pd-catv-clipped-chosen, pd-single]
    settings: [alpha_w, alpha_theta]
curves:
  - {name: cp-multilevel-vs-single, sweeps: [cp-low-step-clipped, cp-single]}
  - {name: cp-stable-multilevel-vs-single, sweeps: [cp-low-step-stable-type-critic, cp-single]}
  - {name: mc-multilevel-vs-single, sweeps: [mc-low-step-clipped, mc-single]}
  - {name: mc-thesis-greedy-vs-single, sweeps: [mc-epsilon-thesis-greedy, mc-single]}
  - {name: mc-fixed-start-multilevel-vs-single, sweeps: [mc-low-step-clipped-fixed-start, mc-single-fixed-start]}
  - {name: pd-multilevel-vs-single, sweeps: [pd-catv-clipped, pd-single]}
  - {name: pd-sarsa-over-types-vs-single, sweeps: [pd-catv-clipped-chosen, pd-single]}
  - {name: acro-multilevel-vs-single, sweeps: [acro-catv-clipped, acro-single]}
