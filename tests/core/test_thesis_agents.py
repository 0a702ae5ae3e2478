"""The thesis code's agents in the plain reference (tests/reference/thesis_code.py) behave as the
code does in what sets them apart from the correct ones: the exploration stream that every seed
shares, the greedy type that is always "backward", the unchosen actor relearning its stale sample,
the single-level cart-pole agent's tenfold action. (The numba kernel, when it comes, is held to
this reference result for result.)"""

import numpy as np
import pytest

from tests.reference.thesis_code import (
    AC_SWITCHES,
    CATV_SWITCHES,
    DAC_SWITCHES,
    PROBLEMS,
    CodeAc,
    CodeCatv,
    CodeDoubleAc,
    Mt19937,
    code_trial,
)

MC = dict(alpha_w=0.001, alpha_theta=0.1, lambda_w=0.9375, lambda_theta=0.0, alpha_r=0.0005, epsilon=0.1,
          truncated=False)
CP = dict(alpha_w=0.001, alpha_theta=0.001, lambda_w=0.9375, lambda_theta=0.75, alpha_r=0.05, epsilon=0.1,
          truncated=False)


def types_chosen(seed: int, steps: int = 300) -> list[int]:
    problem = PROBLEMS["mountaincar"]
    agent, rng, sim = CodeCatv(problem, MC), Mt19937(seed), problem.make()
    sim.reset(Mt19937(seed))
    action = agent.initialize(rng, sim.state)
    chosen = [agent.chosen]
    for _ in range(steps):
        goal = sim.step(action)
        action = agent.update(rng, sim.state, problem.reward(goal), goal)
        chosen.append(agent.chosen)
    return chosen


def test_catv_explores_the_same_way_for_every_seed_and_else_goes_backward():
    a, b = types_chosen(0), types_chosen(1)
    assert a == b  # the type stream is seeded 0 whatever the trial's seed
    forward = a.count(0) / len(a)
    assert 0.0 < forward < 0.15  # forward only when exploring (epsilon / 2 = 0.05 of the steps)


def test_the_unchosen_actor_relearns_its_stale_sample():
    problem = PROBLEMS["mountaincar"]
    agent, rng, sim = CodeCatv(problem, {**MC, "epsilon": 0.0}), Mt19937(0), problem.make()  # always backward
    sim.reset(Mt19937(0))
    agent.actors[0].x, agent.actors[0].a = problem.multi.active(tuple(sim.state)), 0.3  # forward acted once
    before = agent.actors[0].mu.w.copy()
    action = agent.initialize(rng, sim.state)
    for _ in range(5):
        goal = sim.step(action)
        action = agent.update(rng, sim.state, problem.reward(goal), goal)
    assert agent.chosen == 1 and not np.array_equal(agent.actors[0].mu.w, before)


def test_the_single_level_cart_pole_agent_sends_ten_times_its_action():
    problem = PROBLEMS["cartpole"]
    agent, sim = CodeAc(problem, CP), problem.make()
    sim.reset(Mt19937(0))
    sent = agent.initialize(Mt19937(5), sim.state)
    assert sent == pytest.approx(10 * agent.actor.a)


def test_a_code_trial_is_reproducible_and_counts_its_events():
    first = code_trial("cartpole", "thesis_ac", CP, 300, 3)
    assert first == code_trial("cartpole", "thesis_ac", CP, 300, 3)
    total, failures = first
    assert total == -failures and failures > 0


DAC = dict(alpha_w=0.01, alpha_theta=0.001, alpha_w_hat=0.001, alpha_theta_hat=0.01, lambda_w=0.9375,
           lambda_theta=0.75, alpha_r=0.05, truncated=False)


def test_the_double_actor_critics_type_level_learns_at_the_next_state():
    problem = PROBLEMS["cartpole"]
    agent, rng, sim = CodeDoubleAc(problem, DAC), Mt19937(0), problem.make()
    sim.reset(Mt19937(1))
    agent.initialize(rng, sim.state)
    x0, chosen = agent.x, agent.chosen
    far = [0.5, 1.0, 0.1, 1.0]  # a next state that shares few tiles with the first
    x1 = problem.multi.active(tuple(far))
    agent.update(rng, far, -1.0, False)  # a made-up reward, to see where it goes
    sign = (1.0 if chosen == 1 else 0.0) - 0.5  # p_backward is 1/2 before any learning
    only_x1 = [i for i in x1 if i not in x0]
    assert only_x1 and all(agent.theta_hat[i] == pytest.approx(0.01 * -1.0 * sign) for i in only_x1)
    assert all(agent.w_hat[i] == pytest.approx(0.001 * -1.0 * 1.0) for i in x0 if i not in x1)
    assert agent.r_bar == pytest.approx(0.05 * -1.0)  # the average reward moves with the type level's error


@pytest.mark.parametrize("env", ["cartpole", "mountaincar"])
def test_the_double_actor_critic_runs_on_both_problems(env):
    p = {**DAC, "lambda_theta": 0.0} if env == "mountaincar" else DAC
    assert code_trial(env, "thesis_double_ac", p, 200, 2) == code_trial(env, "thesis_double_ac", p, 200, 2)


def run(agent, problem, steps: int, seed: int = 0):
    rng, sim = Mt19937(seed), problem.make()
    sim.reset(Mt19937(seed))
    action = agent.initialize(rng, sim.state)
    actions = [action]
    for _ in range(steps):
        terminal = sim.step(action)
        action = agent.update(rng, sim.state, problem.reward(terminal), terminal)
        actions.append(action)
    return actions


def test_every_catv_switch_is_documented_and_on_by_default():
    agent = CodeCatv(PROBLEMS["mountaincar"], MC)
    assert set(agent.on) == set(CATV_SWITCHES) and all(agent.on.values())


def test_without_the_nan_bug_the_greedy_type_is_the_better_critics():
    problem = PROBLEMS["mountaincar"]
    agent = CodeCatv(problem, {**MC, "epsilon": 0.0, "greedy_nan": False})
    x = problem.multi.active((0.6, 0.0))
    agent.critics[0].w[x] = 1.0  # forward's value above backward's
    assert agent._choose(x) == 0
    agent.critics[1].w[x] = 1.0  # a tie goes backward, as the code's strict ">"
    assert agent._choose(x) == 1


def test_without_the_shared_stream_each_seed_explores_its_own_way():
    problem = PROBLEMS["mountaincar"]
    p = {**MC, "shared_exploration": False}
    first, second = (CodeCatv(problem, p, seed) for seed in (0, 1))
    assert [first._choose([]) for _ in range(200)] != [second._choose([]) for _ in range(200)]


def test_without_stale_learners_every_trace_decays_and_only_the_chosen_adds():
    problem = PROBLEMS["mountaincar"]
    agent = CodeCatv(problem, {**MC, "lambda_theta": 0.75, "epsilon": 0.0, "stale_unchosen": False})
    run(agent, problem, 20)
    unchosen = agent.critics[0]  # always backward: forward is never chosen
    assert len(unchosen.history) == min(20, unchosen.length)  # one entry a step: it decays with time
    assert all(scale == 0.0 for _, scale in unchosen.history)
    assert all(scale == 0.0 for _, scale in agent.actors[0].mu.history)  # no stale gradient pushed
    assert any(scale != 0.0 for _, scale in agent.actors[1].mu.history)


def test_without_unconfined_types_a_sample_stays_in_its_half():
    problem = PROBLEMS["mountaincar"]
    x = problem.multi.active((0.6, 0.0))
    samples = {}
    for confined in (False, True):
        agent = CodeCatv(problem, {**MC, "unconfined_types": not confined})
        backward = agent.actors[1]
        backward.mu.w[:] = 0.2 / sum(problem.multi.weights())  # its mean at +0.2: inside 0 + 3 sigma
        agent.chosen, rng = 1, Mt19937(9)
        samples[confined] = [agent._act(rng, x) for _ in range(200)]
    assert sum(a > 0 for a in samples[False]) > 150  # the code's "backward" pushes forward
    assert max(samples[True]) == 0.0 and all(min(a, 0.0) == b for a, b in zip(samples[False], samples[True],
                                                                                strict=True))


def test_the_cart_pole_switches_give_the_text_s_agent():
    problem = PROBLEMS["cartpole"]
    off = {name: False for name in ("no_average_reward", "shared_decay", "shared_range", "absolute_sigma",
                                    "off_center_mean")}
    code, text = CodeCatv(problem, CP), CodeCatv(problem, {**CP, **off})
    assert code.critics[0].decay == CP["lambda_theta"] and text.critics[0].decay == CP["lambda_w"]
    assert text.ranges == [(0.0, 1.0), (-1.0, 0.0)] and code.ranges == [(-1.0, 1.0), (-1.0, 1.0)]
    x = problem.multi.active((0.0, 0.0, 0.0, 0.0))
    mu, sigma, _, _ = text.actors[1].distribution(x)
    assert (mu, sigma) == pytest.approx((-0.5, 1 / 8))  # mid-interval, W / 8 of a half
    assert code.actors[1].distribution(x)[:2] == pytest.approx((-0.5, 1 / 8))  # +-0.5 and 1/8 on [-1, 1]
    run(text, problem, 50)
    run(code, problem, 50)
    assert text.r_bar != 0.0 and code.r_bar == 0.0


def test_without_the_fixed_start_mountain_car_starts_anywhere_in_its_range():
    car, rng = PROBLEMS["mountaincar"].make({"fixed_start": False}), Mt19937(5)
    starts = []
    for _ in range(500):
        car.reset(rng)
        starts.append(car.state[0])
    assert 0.6 <= min(starts) < 0.62 and 0.78 < max(starts) <= 0.8


def test_the_single_level_switches_give_the_text_s_agent():
    problem = PROBLEMS["cartpole"]
    off = {name: False for name in AC_SWITCHES}
    code, text = CodeAc(problem, CP), CodeAc(problem, {**CP, **off})
    assert set(code.on) == set(AC_SWITCHES) and all(code.on.values())
    assert (code.scale, text.scale) == (10.0, 1.0)
    assert (code.critic.decay, text.critic.decay) == (CP["lambda_theta"], CP["lambda_w"])
    assert (code.coder, text.coder) == (problem.single, problem.correct)
    assert CodeAc(problem, {**CP, "single_level_tiles": False}).coder == problem.multi
    x = text.coder.active((0.0, 0.0, 0.0, 0.0))
    assert text.actor.distribution(x)[1] == pytest.approx(1 / 4) and code.actor.distribution(
        code.coder.active((0.0, 0.0, 0.0, 0.0)))[1] == pytest.approx(1 / 8)
    sim = problem.make()
    sim.reset(Mt19937(0))
    assert text.initialize(Mt19937(5), sim.state) == pytest.approx(text.actor.a)  # sent as sampled


def one_dac_update(w_hat_at_first: float = 0.0, **switches):
    """A fresh cart-pole DAC initialised at one state (its type critic set to ``w_hat_at_first`` there)
    and updated at a far one with reward -1."""
    problem = PROBLEMS["cartpole"]
    agent, rng, sim = CodeDoubleAc(problem, {**DAC, **switches}), Mt19937(0), problem.make()
    sim.reset(Mt19937(1))
    agent.initialize(rng, sim.state)
    x0 = agent.x
    agent.w_hat[x0] = w_hat_at_first
    far = [0.5, 1.0, 0.1, 1.0]
    agent.update(rng, far, -1.0, False)
    return agent, x0, problem.multi.active(tuple(far))


def test_every_dac_switch_is_documented_and_on_by_default():
    agent, _, _ = one_dac_update()
    assert set(agent.on) == set(DAC_SWITCHES) and all(agent.on.values())


def test_without_eligibility_at_the_next_state_the_type_actor_learns_at_the_state_it_chose_in():
    agent, x0, x1 = one_dac_update(eligibility_at_next=False)
    assert any(agent.theta_hat[i] != 0 for i in x0 if i not in x1)
    assert all(agent.theta_hat[i] == 0 for i in x1 if i not in x0)


def test_without_the_type_levels_average_the_average_reward_moves_with_the_low_levels_error():
    code, x0, x1 = one_dac_update(0.01)
    text, _, _ = one_dac_update(0.01, type_level_average=False)
    delta_hat = -1.0 - 0.01 * len(x0) + 0.01 * len(set(x0) & set(x1))  # r - w_hat x(s) + w_hat x(s')
    assert code.r_bar == pytest.approx(0.05 * delta_hat)
    assert text.r_bar == pytest.approx(0.05 * -1.0)  # the low level's delta: its critics know nothing yet
    assert text.lam_w == DAC["lambda_theta"] and one_dac_update(type_decay_theta=False)[0].lam_w == DAC["lambda_w"]
