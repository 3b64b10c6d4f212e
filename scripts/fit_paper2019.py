#!/usr/bin/python3
"""Derive the `paper2019` cost profile: what each operation cost in the
original implementation of "Think Too Fast Nor Too Slow" (Python, TF1, PyBullet).

RaceCar costs are fits to the original runs' per-episode timings
(../shared/reference/paper_racecar_timings.csv):

  training_s = update_s * n_updates + 2 * training_call_s
  acting_s   = traces * trace_s + (path_steps + 20) * search_step_s + episode_s

where path_steps = traces * mean_depth (each trace restores the root and
replays its path from the root, one PyBullet step per level) and the 20 real
steps cost the same PyBullet step (real_step_s = search_step_s), which resolves
their collinearity with episode_s.

1. The per-trace and per-step costs are fitted on each run's first
   EARLY_EPISODES episodes, where the network is untrained and the trees' mean
   depth is known: that of an uninformed search (uniform priors, equal values:
   least-visited child first), simulated here; Ponder's own searches measure the
   same depth there (--depths compares them).
2. With those costs every later episode implies the mean depth the original's
   search reached. Its trees deepen 2-3x as the network learns, far sooner and
   more than Ponder's, so a trace is charged the original's depth, not
   Ponder's: a ramp over the actor's traces from a start depth to an end depth,
   both linear in log2(n_mcts) and clamped to [1, most], between points that
   scale as n_mcts^-exponent (the replay_depth_* keys, budget/cost_profile.h
   ReplayDepth). Its 8 parameters are fitted by Nelder-Mead to the median
   per-episode charge (acting + training) in the windows of episodes
   WINDOWS, per n_mcts, against the original's recorded medians.

The per-trace fixed cost holds the network evaluation (two forward-only TF1
session calls): the RaceCar section charges it in trace_s, with evaluation_s 0.

CartPole, MountainCar and Acrobot have no recorded timings: their environment
and search costs are measured here (CPU time medians) on pure-Python copies of
gym 0.26's CartPole-v1, MountainCar-v0 and Acrobot-v1, running the original's
per-trace operations (deepcopy of the env, env.step, UCT selection and backup
per level). The paper never ran Acrobot; its section was added to the shipped
profile with --add-env, which measures one environment and leaves every other
number of the profile as it was:
  /usr/bin/python3 scripts/fit_paper2019.py --add-env acrobot \
    --write budget/profiles/paper2019.json
and --racecar refits the RaceCar section alone the same way (the shipped one):
  /usr/bin/python3 scripts/fit_paper2019.py --racecar \
    --write budget/profiles/paper2019.json
"""

import argparse
import copy
import csv
import dataclasses
import json
import math
import random
import statistics
import sys
import time
from pathlib import Path

import numpy as np

REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT / "plot"))
import run_files  # noqa: E402
import sweep_files  # noqa: E402

DEFAULT_TIMINGS = REPO_ROOT / ".." / "shared" / "reference" / "paper_racecar_timings.csv"

FIXED_N_MCTS = (16, 32, 64, 128)
STEPS_PER_EPISODE = 20          # RaceCar episodes always have 20 real steps
RACECAR_ENV_HORIZON = 21        # PyBullet racecar terminates after its 21st env step
RACECAR_ACTIONS = 9
RESET_SETTLE_STEPS = 2          # the reset's 100 settle substeps = 2 steps of 50
TRAINING_CALLS_PER_EPISODE = 2  # buffer pass + episode pass
BUDGET_S = 16200.0
REPLAY_CAPACITY = 5000
BATCH_SIZE = 16
EARLY_EPISODES = 25             # untrained-network window of the per-trace and per-step fit
# Windows of episodes in which the modeled charge is compared with the original's.
WINDOWS = ((0, 25), (25, 100), (100, 200), (200, 300), (300, 10**6))
# Nelder-Mead start for the replay depth's parameters (REPLAY_DEPTH_PARAMS
# order; ramp points as logarithms): a per-episode least-squares fit's result.
REPLAY_DEPTH_START = (0.573, 0.239, -0.326, 0.99, 8.832, 10.398, 0.658, 4.515)
REPLAY_DEPTH_STEPS = ((0.1, 0.05, 0.5, 0.1, 0.5, 0.5, 0.1, 0.3),
                      (0.05, 0.02, 0.2, 0.05, 0.2, 0.2, 0.05, 0.1))
NELDER_MEAD_ITERATIONS = 1500
PROXY_EPISODES = 40             # simulated episodes per n_mcts for the depth proxy
VALIDATION_TARGET = 0.10
WINDOW_TARGET = 0.10
UCT_C = 1.0
EVALUATION_RANGE = (0.25, 4.0)  # plausible factors on evaluation_s, the least certain cost
# A new node costs two forward-only TF1 session calls (value and policy), each
# taken as a third of a fitted training update's call (forward + backward +
# Adam on a minibatch of 16): the per-call overhead the fit attributes to the
# network.
SESSION_CALLS_PER_EVALUATION = 2
FORWARD_SHARE_OF_UPDATE = 1.0 / 3.0


# ---------------------------------------------------------------- data

def load_timings(path):
    """Rows of the timing CSV with numeric fields converted."""
    rows = []
    with open(path, newline="") as f:
        for raw in csv.DictReader(f):
            rows.append({
                "n_mcts": raw["n_mcts"],
                "run": int(raw["run"]),
                "episode": int(raw["episode"]),
                "acting_s": float(raw["acting_s"]),
                "training_s": float(raw["training_s"]),
                "cumulative_s": float(raw["cumulative_s"]),
                "traces": float(raw["traces"]),
                "n_updates": float(raw["n_updates"]),
                "duplicate_of": raw["duplicate_of"],
            })
    return rows


def drop_duplicates(rows):
    """Keep one copy of each duplicated episode.

    `duplicate_of` marks both members of a copied pair, so dropping every
    marked row would discard both; a marked row is dropped only when a row with
    the same (n_mcts, acting_s, training_s) has already been kept.
    """
    kept, seen = [], set()
    for row in rows:
        key = (row["n_mcts"], row["acting_s"], row["training_s"])
        if row["duplicate_of"] and key in seen:
            continue
        seen.add(key)
        kept.append(row)
    return kept


def fixed_rows(rows):
    return [r for r in rows if r["n_mcts"] != "adaptive"]


def n_updates_for_episode(episode):
    return math.floor(min(REPLAY_CAPACITY, STEPS_PER_EPISODE * (episode + 1)) / BATCH_SIZE) + 1


# ---------------------------------------------------------------- fitting

def least_squares(columns, y):
    """Coefficients, R^2 and median relative error of y ~ columns."""
    a = np.column_stack(columns)
    y = np.asarray(y)
    coef, *_ = np.linalg.lstsq(a, y, rcond=None)
    return coef, fit_quality(a @ coef, y)


def fit_quality(predicted, y):
    """(R^2, median relative error) of a prediction."""
    predicted, y = np.asarray(predicted), np.asarray(y)
    r2 = 1.0 - np.sum((y - predicted) ** 2) / np.sum((y - y.mean()) ** 2)
    return float(r2), float(np.median(np.abs(predicted - y) / y))


def fit_training(rows):
    """update_s and training_call_s from the fixed-n_mcts rows."""
    coef, (r2, mre) = least_squares(
        [[r["n_updates"] for r in rows], [TRAINING_CALLS_PER_EPISODE] * len(rows)],
        [r["training_s"] for r in rows])
    return {"update_s": float(coef[0]), "training_call_s": float(coef[1]), "r2": r2, "mre": mre}


def training_model_s(fit, n_updates):
    return fit["update_s"] * n_updates + TRAINING_CALLS_PER_EPISODE * fit["training_call_s"]


def acting_model_s(fit, traces, depth):
    return (traces * fit["fixed_trace_s"]
            + (traces * depth + STEPS_PER_EPISODE) * fit["search_step_s"]
            + fit["episode_s"])


def fit_acting(rows, depth_of, free_intercept):
    """fixed_trace_s, search_step_s (= real_step_s) and episode_s.

    With free_intercept, episode_s is fitted; otherwise (or if the fit makes it
    negative) it is tied to RESET_SETTLE_STEPS PyBullet steps, the settle
    substeps of the reset.
    """
    depths = [depth_of(int(r["n_mcts"]), r["episode"]) for r in rows]
    traces = [r["traces"] for r in rows]
    steps = [r["traces"] * d + STEPS_PER_EPISODE for r, d in zip(rows, depths)]
    acting = [r["acting_s"] for r in rows]
    if free_intercept:
        coef, (r2, mre) = least_squares([traces, steps, [1.0] * len(rows)], acting)
        if coef[2] >= 0:
            return {"fixed_trace_s": float(coef[0]), "search_step_s": float(coef[1]),
                    "episode_s": float(coef[2]), "intercept": "fitted",
                    "r2": r2, "mre": mre, "rows": len(rows)}
    coef, (r2, mre) = least_squares([traces, [s + RESET_SETTLE_STEPS for s in steps]], acting)
    return {"fixed_trace_s": float(coef[0]), "search_step_s": float(coef[1]),
            "episode_s": RESET_SETTLE_STEPS * float(coef[1]),
            "intercept": f"tied to {RESET_SETTLE_STEPS} PyBullet steps",
            "r2": r2, "mre": mre, "rows": len(rows)}


# ---------------------------------------------------------------- tree depth

def depth_rows(path):
    """(n_mcts, episode, mean_depth) rows from a CSV n_mcts,episode,mean_depth
    or from a Ponder sweep folder (the episodes of its finished fixed runs)."""
    if not path.is_dir():
        with open(path, newline="") as f:
            for raw in csv.DictReader(f):
                yield int(raw["n_mcts"]), int(raw["episode"]), float(raw["mean_depth"])
        return
    for run in sweep_files.read_runs(path):
        if run.get("planning", "fixed") != "fixed":
            continue
        for raw in run_files.read_episodes(sweep_files.run_dir(path, run)):
            yield int(run["n_mcts"]), int(raw["episode"]), float(raw["mean_depth"])


def load_depth_table(path):
    """{n_mcts: sorted [(episode, mean_depth)]}, averaging repeated episodes."""
    samples = {}
    for n_mcts, episode, depth in depth_rows(path):
        samples.setdefault((n_mcts, episode), []).append(depth)
    if not samples:
        sys.exit(f"{path}: no depth rows")
    table = {}
    for (n, ep), values in sorted(samples.items()):
        table.setdefault(n, []).append((ep, statistics.fmean(values)))
    return table


class ProxyNode:
    """Visit counts of an uninformed search node (children created lazily)."""
    __slots__ = ("children", "counts")

    def __init__(self):
        self.children = [None] * RACECAR_ACTIONS
        self.counts = [0] * RACECAR_ACTIONS


def proxy_episode_depth(n_mcts, rng):
    """Mean trace depth of one RaceCar episode searched with an untrained network.

    Uniform priors and equal values make the original's UCT rule pick the least
    visited action (ties at random); the tree is reused after each real step,
    whose action is sampled from the root visit counts.
    """
    root, total_depth = ProxyNode(), 0
    for t in range(STEPS_PER_EPISODE):
        for _ in range(n_mcts):
            node, depth, path = root, 0, []
            while True:
                fewest = min(node.counts)
                action = rng.choice([a for a, n in enumerate(node.counts) if n == fewest])
                depth += 1
                path.append((node, action))
                if node.children[action] is None:
                    node.children[action] = ProxyNode()
                    break
                node = node.children[action]
                if t + depth >= RACECAR_ENV_HORIZON:
                    break
            for visited, action in path:
                visited.counts[action] += 1
            total_depth += depth
        action = rng.choices(range(RACECAR_ACTIONS), weights=root.counts)[0]
        root = root.children[action]
    return total_depth / (n_mcts * STEPS_PER_EPISODE)


def proxy_depth_lookup():
    """depth_of(n_mcts, episode) from the uninformed-search proxy."""
    rng = random.Random(2019)
    depth = {n: statistics.fmean(proxy_episode_depth(n, rng) for _ in range(PROXY_EPISODES))
             for n in FIXED_N_MCTS}
    return lambda n_mcts, episode: depth[n_mcts]


# ---------------------------------------------------------------- the original's depth over a run

REPLAY_DEPTH_PARAMS = ("start", "start_per_doubling", "end", "end_per_doubling",
                       "log_ramp_from_steps", "log_ramp_width_steps", "ramp_exponent", "most")


def ramp_integral(s, ramp_from, ramp_to):
    """The ramp's rise (0 to 1) integrated over progress 0..s (real steps)."""
    return np.where(s <= ramp_from, 0.0,
                    np.where(s <= ramp_to,
                             (s - ramp_from) ** 2 / (2 * np.maximum(ramp_to - ramp_from, 1e-9)),
                             (ramp_to - ramp_from) / 2 + (s - ramp_to)))


def replay_mean_depth(p, n, episode):
    """Mean depth over an episode of a run at n traces per step (arrays
    broadcast), as budget/cost_profile.cc ReplayDepth charges it: progress is
    the actor's traces over n, i.e. its real steps."""
    a0, b0, a1, b1, log_from, log_width, exponent, most = p
    ramp_from = np.exp(log_from) * n ** (-exponent)
    ramp_to = ramp_from + np.exp(log_width) * n ** (-exponent)
    s0, s1 = STEPS_PER_EPISODE * episode, STEPS_PER_EPISODE * (episode + 1)
    rise = (ramp_integral(s1, ramp_from, ramp_to) - ramp_integral(s0, ramp_from, ramp_to)) \
        / STEPS_PER_EPISODE
    doublings = np.log2(n)
    start = np.clip(a0 + b0 * doublings, 1, most)
    end = np.clip(a1 + b1 * doublings, 1, most)
    return (1 - rise) * start + rise * end


def episode_charge_s(acting, training, p, n, episode, n_updates):
    """Modeled acting + training seconds of an episode."""
    traces = STEPS_PER_EPISODE * n
    return (traces * acting["fixed_trace_s"]
            + (traces * replay_mean_depth(p, n, episode) + STEPS_PER_EPISODE)
            * acting["search_step_s"]
            + acting["episode_s"] + training["update_s"] * n_updates
            + TRAINING_CALLS_PER_EPISODE * training["training_call_s"])


def nelder_mead(loss, start, steps, iterations):
    """Minimises loss from start (a simplex of one step along each axis)."""
    points = [np.array(start, float)]
    for i, step in enumerate(steps):
        x = np.array(start, float)
        x[i] += step
        points.append(x)
    values = [loss(x) for x in points]
    for _ in range(iterations):
        order = np.argsort(values)
        points, values = [points[i] for i in order], [values[i] for i in order]
        centre = np.mean(points[:-1], axis=0)
        reflected = centre + (centre - points[-1])
        at_reflected = loss(reflected)
        if at_reflected < values[0]:
            expanded = centre + 2 * (centre - points[-1])
            at_expanded = loss(expanded)
            points[-1], values[-1] = ((expanded, at_expanded) if at_expanded < at_reflected
                                      else (reflected, at_reflected))
        elif at_reflected < values[-2]:
            points[-1], values[-1] = reflected, at_reflected
        else:
            contracted = centre + 0.5 * (points[-1] - centre)
            at_contracted = loss(contracted)
            if at_contracted < values[-1]:
                points[-1], values[-1] = contracted, at_contracted
            else:
                points = [points[0] + 0.5 * (x - points[0]) for x in points]
                values = [loss(x) for x in points]
    best = int(np.argmin(values))
    return points[best], values[best]


def window_groups(rows):
    """[(mask over rows, the original's median charge)] per n_mcts and window."""
    n = np.array([int(r["n_mcts"]) for r in rows], float)
    episode = np.array([r["episode"] for r in rows], float)
    charge = np.array([r["acting_s"] + r["training_s"] for r in rows])
    groups = []
    for n_mcts in FIXED_N_MCTS:
        for lo, hi in WINDOWS:
            mask = (n == n_mcts) & (episode >= lo) & (episode < hi)
            if mask.sum():
                groups.append((n_mcts, (lo, hi), mask, float(np.median(charge[mask]))))
    return groups


def fit_replay_depth(rows, acting, training):
    """The replay depth's parameters: the squared log ratios of modeled to
    recorded median charge per window and n_mcts, summed, at their least."""
    n = np.array([int(r["n_mcts"]) for r in rows], float)
    episode = np.array([r["episode"] for r in rows], float)
    updates = np.array([r["n_updates"] for r in rows], float)
    groups = window_groups(rows)

    def loss(p):
        charge = episode_charge_s(acting, training, p, n, episode, updates)
        return sum(np.log(np.median(charge[mask]) / recorded) ** 2
                   for _, _, mask, recorded in groups)
    p = REPLAY_DEPTH_START
    for steps in REPLAY_DEPTH_STEPS:
        p, value = nelder_mead(loss, p, steps, NELDER_MEAD_ITERATIONS)
    return p, value


def replay_depth_keys(p):
    """The profile's replay_depth_* keys from the fitted parameters."""
    a0, b0, a1, b1, log_from, log_width, exponent, most = p
    ramp_from = math.exp(log_from)
    return {
        "replay_depth_start": a0,
        "replay_depth_start_per_doubling": b0,
        "replay_depth_end": a1,
        "replay_depth_end_per_doubling": b1,
        "replay_depth_most": most,
        "replay_depth_ramp_from_steps": ramp_from,
        "replay_depth_ramp_to_steps": ramp_from + math.exp(log_width),
        "replay_depth_ramp_exponent": exponent,
    }


# ---------------------------------------------------------------- validation

def simulate_run(n_mcts, acting, training, depth):
    """Episodes completed by BUDGET_S and training share, with fitted costs."""
    clock, train_total, episode = 0.0, 0.0, 0
    while True:
        act = acting_model_s(acting, STEPS_PER_EPISODE * n_mcts,
                             float(replay_mean_depth(depth, n_mcts, episode)))
        train = training_model_s(training, n_updates_for_episode(episode))
        if clock + act + train > BUDGET_S:
            return episode, train_total / clock
        clock += act + train
        train_total += train
        episode += 1


def recorded_runs(all_rows, kept_rows, n_mcts):
    """{run: (episodes by BUDGET_S, training share)}; copies of another run are left out."""
    kept_ids = {id(r) for r in kept_rows}
    runs = {}
    for run in sorted({r["run"] for r in all_rows if r["n_mcts"] == str(n_mcts)}):
        within = [r for r in all_rows if r["n_mcts"] == str(n_mcts) and r["run"] == run
                  and r["cumulative_s"] <= BUDGET_S]
        if not any(id(r) in kept_ids for r in within):
            continue
        train = sum(r["training_s"] for r in within)
        runs[run] = (len(within), train / sum(r["acting_s"] + r["training_s"] for r in within))
    return runs


def implied_depth(row, acting):
    """The mean depth at which the fitted acting costs reproduce a row exactly."""
    per_trace = (row["acting_s"] - acting["episode_s"]
                 - STEPS_PER_EPISODE * acting["search_step_s"]) / row["traces"]
    return (per_trace - acting["fixed_trace_s"]) / acting["search_step_s"]


# ---------------------------------------------------------------- gym-style envs

@dataclasses.dataclass
class EnvSpec:
    """The fields of gym 0.26's EnvSpec that gym.make attaches to env.spec."""
    id: str
    entry_point: str
    reward_threshold: float
    max_episode_steps: int
    nondeterministic: bool = False
    order_enforce: bool = True
    autoreset: bool = False
    disable_env_checker: bool = False
    apply_api_compatibility: bool = False
    kwargs: dict = dataclasses.field(default_factory=dict)
    namespace: str = None
    name: str = ""
    version: int = 0


class Discrete:
    """gym 0.26 spaces.Discrete: the attributes and contains() check step uses."""

    def __init__(self, n):
        self.n, self.start = np.int64(n), np.int64(0)
        self._shape, self.dtype, self._np_random = (), np.dtype(np.int64), None

    def contains(self, x):
        if isinstance(x, int):
            as_int64 = np.int64(x)
        elif isinstance(x, (np.generic, np.ndarray)) and x.dtype.char in np.typecodes["AllInteger"] \
                and x.shape == ():
            as_int64 = np.int64(x)
        else:
            return False
        return bool(self.start <= as_int64 < self.start + self.n)


class Box:
    """gym 0.26 spaces.Box: the attributes a deepcopy copies."""

    def __init__(self, low, high, dtype):
        self.dtype = np.dtype(dtype)
        self.low, self.high = np.asarray(low, dtype), np.asarray(high, dtype)
        self._shape = self.low.shape
        self.bounded_below, self.bounded_above = -np.inf < self.low, np.inf > self.high
        self.low_repr, self.high_repr = str(self.low), str(self.high)
        self._np_random = None


class CartPole:
    """gym 0.26 CartPole-v1 (classic_control/cartpole.py), rendering left out."""

    def __init__(self):
        self.gravity, self.masscart, self.masspole = 9.8, 1.0, 0.1
        self.total_mass = self.masspole + self.masscart
        self.length = 0.5
        self.polemass_length = self.masspole * self.length
        self.force_mag, self.tau, self.kinematics_integrator = 10.0, 0.02, "euler"
        self.theta_threshold_radians = 12 * 2 * math.pi / 360
        self.x_threshold = 2.4
        high = np.array([self.x_threshold * 2, np.finfo(np.float32).max,
                         self.theta_threshold_radians * 2, np.finfo(np.float32).max],
                        dtype=np.float32)
        self.action_space = Discrete(2)
        self.observation_space = Box(-high, high, np.float32)
        self.render_mode, self.screen_width, self.screen_height = None, 600, 400
        self.screen, self.clock, self.isopen = None, None, True
        self.state, self.steps_beyond_terminated = None, None
        self.spec = EnvSpec("CartPole-v1", "gym.envs.classic_control.cartpole:CartPoleEnv",
                            475.0, 500)
        self._np_random = np.random.Generator(np.random.PCG64(0))

    def reset(self):
        self.state = self._np_random.uniform(low=-0.05, high=0.05, size=(4,))
        self.steps_beyond_terminated = None
        return np.array(self.state, dtype=np.float32), {}

    def step(self, action):
        assert self.action_space.contains(action), f"{action!r} ({type(action)}) invalid"
        assert self.state is not None, "Call reset before using step method."
        x, x_dot, theta, theta_dot = self.state
        force = self.force_mag if action == 1 else -self.force_mag
        costheta, sintheta = math.cos(theta), math.sin(theta)
        temp = (force + self.polemass_length * theta_dot**2 * sintheta) / self.total_mass
        thetaacc = (self.gravity * sintheta - costheta * temp) / (
            self.length * (4.0 / 3.0 - self.masspole * costheta**2 / self.total_mass))
        xacc = temp - self.polemass_length * thetaacc * costheta / self.total_mass
        x = x + self.tau * x_dot
        x_dot = x_dot + self.tau * xacc
        theta = theta + self.tau * theta_dot
        theta_dot = theta_dot + self.tau * thetaacc
        self.state = (x, x_dot, theta, theta_dot)
        terminated = bool(x < -self.x_threshold or x > self.x_threshold
                          or theta < -self.theta_threshold_radians
                          or theta > self.theta_threshold_radians)
        if not terminated:
            reward = 1.0
        elif self.steps_beyond_terminated is None:
            self.steps_beyond_terminated, reward = 0, 1.0
        else:
            self.steps_beyond_terminated += 1
            reward = 0.0
        return np.array(self.state, dtype=np.float32), reward, terminated, False, {}


class MountainCar:
    """gym 0.26 MountainCar-v0 (classic_control/mountain_car.py), rendering left out."""

    def __init__(self):
        self.min_position, self.max_position = -1.2, 0.6
        self.max_speed, self.goal_position, self.goal_velocity = 0.07, 0.5, 0
        self.force, self.gravity = 0.001, 0.0025
        self.low = np.array([self.min_position, -self.max_speed], dtype=np.float32)
        self.high = np.array([self.max_position, self.max_speed], dtype=np.float32)
        self.render_mode, self.screen_width, self.screen_height = None, 600, 400
        self.screen, self.clock, self.isopen = None, None, True
        self.action_space = Discrete(3)
        self.observation_space = Box(self.low, self.high, np.float32)
        self.state = None
        self.spec = EnvSpec("MountainCar-v0", "gym.envs.classic_control:MountainCarEnv",
                            -110.0, 200)
        self._np_random = np.random.Generator(np.random.PCG64(0))

    def reset(self):
        self.state = np.array([self._np_random.uniform(low=-0.6, high=-0.4), 0])
        return np.array(self.state, dtype=np.float32), {}

    def step(self, action):
        assert self.action_space.contains(action), f"{action!r} ({type(action)}) invalid"
        position, velocity = self.state
        velocity += (action - 1) * self.force + math.cos(3 * position) * (-self.gravity)
        velocity = np.clip(velocity, -self.max_speed, self.max_speed)
        position += velocity
        position = np.clip(position, self.min_position, self.max_position)
        if position == self.min_position and velocity < 0:
            velocity = 0
        terminated = bool(position >= self.goal_position and velocity >= self.goal_velocity)
        reward = -1.0
        self.state = (position, velocity)
        return np.array(self.state, dtype=np.float32), reward, terminated, False, {}


class Acrobot:
    """gym 0.26 Acrobot-v1 (classic_control/acrobot.py), rendering left out."""

    dt = 0.2
    LINK_LENGTH_1, LINK_LENGTH_2 = 1.0, 1.0
    LINK_MASS_1, LINK_MASS_2 = 1.0, 1.0
    LINK_COM_POS_1, LINK_COM_POS_2 = 0.5, 0.5
    LINK_MOI = 1.0
    MAX_VEL_1, MAX_VEL_2 = 4 * np.pi, 9 * np.pi
    AVAIL_TORQUE = [-1.0, 0.0, +1]
    torque_noise_max = 0.0
    book_or_nips = "book"

    def __init__(self):
        self.render_mode, self.screen_dim, self.screen, self.clock, self.isopen = \
            None, 500, None, None, True
        high = np.array([1.0, 1.0, 1.0, 1.0, self.MAX_VEL_1, self.MAX_VEL_2], dtype=np.float32)
        self.observation_space = Box(-high, high, np.float32)
        self.action_space = Discrete(3)
        self.state = None
        self.spec = EnvSpec("Acrobot-v1", "gym.envs.classic_control.acrobot:AcrobotEnv",
                            -100.0, 500)
        self._np_random = np.random.Generator(np.random.PCG64(0))

    def reset(self):
        self.state = self._np_random.uniform(low=-0.1, high=0.1, size=(4,)).astype(np.float32)
        return self._get_ob(), {}

    def step(self, a):
        s = self.state
        torque = self.AVAIL_TORQUE[a]
        if self.torque_noise_max > 0:
            torque += self._np_random.uniform(-self.torque_noise_max, self.torque_noise_max)
        s_augmented = np.append(s, torque)
        ns = rk4(self._dsdt, s_augmented, [0, self.dt])
        ns[0] = wrap(ns[0], -np.pi, np.pi)
        ns[1] = wrap(ns[1], -np.pi, np.pi)
        ns[2] = bound(ns[2], -self.MAX_VEL_1, self.MAX_VEL_1)
        ns[3] = bound(ns[3], -self.MAX_VEL_2, self.MAX_VEL_2)
        self.state = ns
        terminated = self._terminal()
        reward = -1.0 if not terminated else 0.0
        return self._get_ob(), reward, terminated, False, {}

    def _get_ob(self):
        s = self.state
        return np.array([np.cos(s[0]), np.sin(s[0]), np.cos(s[1]), np.sin(s[1]), s[2], s[3]],
                        dtype=np.float32)

    def _terminal(self):
        s = self.state
        return bool(-np.cos(s[0]) - np.cos(s[1] + s[0]) > 1.0)

    def _dsdt(self, s_augmented):
        m1, m2 = self.LINK_MASS_1, self.LINK_MASS_2
        l1 = self.LINK_LENGTH_1
        lc1, lc2 = self.LINK_COM_POS_1, self.LINK_COM_POS_2
        I1 = I2 = self.LINK_MOI
        g = 9.8
        a = s_augmented[-1]
        s = s_augmented[:-1]
        theta1, theta2, dtheta1, dtheta2 = s[0], s[1], s[2], s[3]
        d1 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * np.cos(theta2)) + I1 + I2
        d2 = m2 * (lc2**2 + l1 * lc2 * np.cos(theta2)) + I2
        phi2 = m2 * lc2 * g * np.cos(theta1 + theta2 - np.pi / 2.0)
        phi1 = (-m2 * l1 * lc2 * dtheta2**2 * np.sin(theta2)
                - 2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * np.sin(theta2)
                + (m1 * lc1 + m2 * l1) * g * np.cos(theta1 - np.pi / 2) + phi2)
        ddtheta2 = (a + d2 / d1 * phi1 - m2 * l1 * lc2 * dtheta1**2 * np.sin(theta2) - phi2) / (
            m2 * lc2**2 + I2 - d2**2 / d1)
        ddtheta1 = -(d2 * ddtheta2 + phi1) / d1
        return dtheta1, dtheta2, ddtheta1, ddtheta2, 0.0


def wrap(x, m, M):
    """gym's acrobot.wrap."""
    diff = M - m
    while x > M:
        x = x - diff
    while x < m:
        x = x + diff
    return x


def bound(x, m, M):
    """gym's acrobot.bound."""
    return min(max(x, m), M)


def rk4(derivs, y0, t):
    """gym's acrobot.rk4."""
    yout = np.zeros((len(t), len(y0)), np.float_)
    yout[0] = y0
    for i in np.arange(len(t) - 1):
        this = t[i]
        dt = t[i + 1] - this
        dt2 = dt / 2.0
        y0 = yout[i]
        k1 = np.asarray(derivs(y0))
        k2 = np.asarray(derivs(y0 + dt2 * k1))
        k3 = np.asarray(derivs(y0 + dt2 * k2))
        k4 = np.asarray(derivs(y0 + dt * k3))
        yout[i + 1] = y0 + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return yout[-1][:4]


# ---------------------------------------------------------------- original's search objects

class Action:
    """A tree edge as in alphazero_singleplayer (W, n, Q; child created on expansion)."""

    def __init__(self, index, parent_state, q_init):
        self.index, self.parent_state = index, parent_state
        self.W, self.n, self.Q = 0.0, 0, q_init

    def update(self, r):
        self.n += 1
        self.W += r
        self.Q = self.W / self.n


class State:
    """A tree node as in alphazero_singleplayer, with the network's outputs given."""

    def __init__(self, index, r, terminal, parent_action, na, value, priors):
        self.index, self.r, self.terminal = index, r, terminal
        self.parent_action, self.n, self.na = parent_action, 0, na
        self.V = value
        self.child_actions = [Action(a, self, value) for a in range(na)]
        self.priors = priors

    def select(self, c, nu, sigma):
        uct = np.array([(a.Q - nu) / sigma + prior * c * (np.sqrt(self.n) / (a.n + 1))
                        for a, prior in zip(self.child_actions, self.priors)])
        return self.child_actions[argmax(uct)]

    def update(self):
        self.n += 1


def argmax(x):
    """The original helper: a uniformly random index among the maxima."""
    x = x.flatten()
    return random.choice(np.argwhere(x == np.max(x)).flatten())


def visited_state(na, obs):
    """A node whose actions have been visited unevenly, as mid-search."""
    state = State(obs, 1.0, False, None, na,
                  np.array(0.3), np.full(na, 1.0 / na, np.float32))
    for i, action in enumerate(state.child_actions):
        for _ in range(i + 1):
            action.update(0.5 + 0.1 * i)
            state.update()
    return state


# ---------------------------------------------------------------- measurement

def median_cpu_s(operation, setup=lambda: None, repeats=41, inner=200):
    """Median over `repeats` blocks of the CPU time of one operation.

    `setup()` runs untimed before each block and returns the operation's
    argument; the cost of an empty call is subtracted.
    """
    def block_time(op):
        arg = setup()
        start = time.process_time()
        for _ in range(inner):
            op(arg)
        return (time.process_time() - start) / inner
    def empty(arg):
        return None
    times = sorted(block_time(operation) - block_time(empty) for _ in range(repeats))
    return max(0.0, times[len(times) // 2])


def stepping(env_template, actions):
    """(setup, operation): step a fresh copy of the env through `actions`."""
    def setup():
        return copy.deepcopy(env_template), iter(actions)
    def step(arg):
        env, sequence = arg
        env.step(next(sequence))
    return setup, step


def root_results(root, temp=1.0):
    """The original's end-of-search root output (pi target, V target)."""
    counts = np.array([a.n for a in root.child_actions])
    q = np.array([a.Q for a in root.child_actions])
    x = (counts / np.max(counts)) ** temp
    pi = np.abs(x / np.sum(x))
    return pi, np.sum((counts / np.sum(counts)) * q)[None]


def measure_env(make_env, actions):
    """CPU seconds of the original's operations on one gym-style environment."""
    env = make_env()
    env.reset()
    env.step(actions[0])
    na = int(env.action_space.n)
    obs = np.zeros(len(env.observation_space.low), np.float32)
    rest = np.zeros(len(env.state), np.float32)  # the state put back after a real step
    node = visited_state(na, obs)
    leaf = node.child_actions[-1]
    setup_step, step = stepping(env, actions)
    def backup_level(_):
        leaf.update(node.r + 1.0 * 0.5)
        node.update()
    def real_step(_):
        pi, _v = root_results(node)
        a = np.random.choice(len(pi), p=pi)
        s1 = env.step(int(a))[0]
        np.linalg.norm(s1 - node.index)
        copy.deepcopy(env)   # the checkpoint saved after every real step
        env.state = tuple(float(v) for v in rest)
    priors = np.full(na, 1.0 / na, np.float32)
    measured = {
        "deepcopy_s": median_cpu_s(lambda _: copy.deepcopy(env)),
        "step_s": median_cpu_s(step, setup_step, inner=len(actions)),
        "select_s": median_cpu_s(lambda _: node.select(UCT_C, 0.1, 1.3)),
        "backup_level_s": median_cpu_s(backup_level),
        "new_node_s": median_cpu_s(lambda _: State(obs, 1.0, False, leaf, na, np.array(0.3), priors)),
        "real_step_s": median_cpu_s(real_step),
        "reset_s": median_cpu_s(lambda _: env.reset()),
    }
    return measured


def measure_racecar_node_s():
    """CPU seconds of a RaceCar node's Python objects (9 actions), network outputs given."""
    obs = np.zeros(2, np.float32)
    parent = visited_state(RACECAR_ACTIONS, obs).child_actions[0]
    priors = np.full(RACECAR_ACTIONS, 1.0 / RACECAR_ACTIONS, np.float32)
    return median_cpu_s(lambda _: State(obs, 1.0, False, parent, RACECAR_ACTIONS,
                                        np.array(0.3), priors))


# Each classic-control environment with the actions it is stepped through.
PYTHON_ENVS = {
    "cartpole": (CartPole, [0, 1] * 50),               # alternating keeps the pole up
    "mountaincar": (MountainCar, [2] * 50 + [0] * 50),
    "acrobot": (Acrobot, [2] * 25 + [0] * 25 + [1] * 50),
}


def measure_python(names=tuple(PYTHON_ENVS)):
    return {name: measure_env(*PYTHON_ENVS[name]) for name in names}


# ---------------------------------------------------------------- profile

def sig4(x):
    return float(f"{x:.4g}")


def rounded(section):
    return {k: (v if isinstance(v, bool) else sig4(v)) for k, v in section.items()}


def python_section(m):
    """Acting costs of a pure-Python gym env from the measurements."""
    return {
        "trace_s": m["deepcopy_s"] + m["new_node_s"],
        "search_step_s": m["step_s"] + m["select_s"] + m["backup_level_s"],
        "replay_path": True,
        "real_step_s": m["real_step_s"],
        "episode_s": m["reset_s"],
    }


def racecar_section(acting, depth):
    """RaceCar's costs: the fitted fixed cost per trace (its evaluation
    included) and PyBullet step, the original's depths over a run."""
    return rounded({
        "trace_s": acting["fixed_trace_s"],
        "search_step_s": acting["search_step_s"],
        "replay_path": True,
        "evaluation_s": 0.0,
        "real_step_s": acting["search_step_s"],
        "episode_s": acting["episode_s"],
        **replay_depth_keys(depth),
    })


def build_profile(training, acting, depth, evaluation_s, measured):
    classic = {name: python_section(m) for name, m in measured.items()}
    default = dict(classic["cartpole"], evaluation_s=evaluation_s,
                   update_s=training["update_s"], update_sample_s=0.0,
                   training_call_s=training["training_call_s"], flop_s=0.0)
    costs = {name: rounded(section) for name, section in
             {"default": default, **classic}.items()}
    costs["racecar"] = racecar_section(acting, depth)
    return {
        "name": "paper2019",
        "description": describe(costs),
        "budget_check": "episode",
        "costs": costs,
        "sources": sources(acting),
    }


def describe(costs):
    ev = costs["default"]["evaluation_s"]
    lo, hi = EVALUATION_RANGE
    return (
        "Costs of the original implementation of Moerland et al. 2020 (Python 3, TF1 sessions "
        "on CPU, PyBullet racecar, gym classic control), so that a modeled-clock run spends its "
        "budget as the paper's code did; the budget is checked between episodes, as there. "
        "RaceCar and training costs are least-squares fits to the 15 shipped RaceCar runs' "
        "per-episode timings (paper_racecar_timings.csv): a trace restores the root and replays "
        "its path, one PyBullet step per level (search_step_s = real_step_s), its fixed cost "
        f"and the step's fitted on each run's first {EARLY_EPISODES} episodes, where the "
        "untrained network's trees have a known depth; later, a trace is charged the depth the "
        "original's search reached at that point of its run (replay_depth_*: a ramp over the "
        "actor's traces, fitted to the recorded per-episode times), not the depth Ponder's "
        "reached; training is update_s per minibatch of 16 plus training_call_s per call, two "
        "calls per episode. " +
        "CartPole and MountainCar acting costs are CPU-time medians, measured on a modern CPU, "
        "of pure-Python copies of gym 0.26's environments running the original's deepcopy, "
        "step, UCT selection and backup.\n\n"
        f"Least certain: evaluation_s = {ev:g} s per network evaluation: a new node makes two "
        "forward-only TF1 session calls (value and policy), each taken as a third of a fitted "
        "training update's call (forward, backward and Adam on 16 samples). It sets most of a "
        "CartPole/MountainCar trace's cost. Plausible range "
        f"x{lo:g}..x{hi:g} ({sig4(ev * lo):g}..{sig4(ev * hi):g} s): the low end is two bare "
        "session.run calls, the high end the first RaceCar fit's fixed cost per trace (0.03545 "
        "s, on Ponder's depths). The RaceCar refit puts the whole fixed cost per trace, "
        f"evaluation included, at {costs['racecar']['trace_s']:g} s, in the low half; "
        "RaceCar charges it in racecar.trace_s (racecar.evaluation_s 0)."
    )


def sources(acting):
    src = {
        "default.update_s": "RaceCar training least squares: training_s = update_s*n_updates "
                            "+ 2*training_call_s, fixed-n_mcts rows",
        "default.training_call_s": "same fit; per call into training, 2 calls per episode",
        "default.update_sample_s": "0: batches are always 16 (last one 16-31), so a per-sample "
                                   "term is not separable from update_s",
        "default.evaluation_s": "2 forward-only TF1 session calls per new node, each 1/3 of the "
                                "fitted update_s; least certain, range "
                                "x{:g}..x{:g}".format(*EVALUATION_RANGE),
        "default.flop_s": "0: costs are per call, not per FLOP",
        "default.replay_path": "the original deep-copies/restores the env at the root each "
                               "trace and replays the path",
        **racecar_sources(acting),
    }
    src.update(python_sources("default"))
    for env in PYTHON_ENVS:
        src.update(python_sources(env))
    return src


def racecar_sources(acting):
    """Where the RaceCar section's numbers come from."""
    fit = ("scripts/fit_paper2019.py RaceCar acting least squares on each run's first "
           f"{EARLY_EPISODES} episodes, at the untrained network's known depth (uninformed-search "
           "proxy, = Ponder's measured)")
    depth = ("scripts/fit_paper2019.py: Nelder-Mead fit of the original's depth over its run "
             "(implied by the acting fit's costs) to the median recorded per-episode charge per "
             "n_mcts 16/32/64/128 and window of episodes "
             + ", ".join(f"{lo}-{hi}" if hi < 10**6 else f"{lo}+" for lo, hi in WINDOWS))
    return {
        "racecar.trace_s": f"{fit}: fixed cost per trace (root restore, the new node's two "
                           "TF1 session calls, Python bookkeeping; not separable)",
        "racecar.evaluation_s": "0: the evaluation is charged in racecar.trace_s",
        "racecar.search_step_s": f"{fit}: cost per replayed PyBullet step",
        "racecar.replay_path": "the original restores the root and replays the path per trace",
        "racecar.real_step_s": "set equal to search_step_s (the same PyBullet step); makes "
                               "20*real_step_s separable from episode_s",
        "racecar.episode_s": f"{fit}: intercept, {acting['intercept']} (reset with its "
                             "settle substeps, end-of-episode bookkeeping)",
        "racecar.replay_depth_start": f"{depth}: mean depth before the ramp at 1 trace per "
                                      "step (early episodes: the untrained network's)",
        "racecar.replay_depth_start_per_doubling": f"{depth}: its rise per doubling of n_mcts",
        "racecar.replay_depth_end": f"{depth}: mean depth after the ramp at 1 trace per step",
        "racecar.replay_depth_end_per_doubling": f"{depth}: its rise per doubling of n_mcts",
        "racecar.replay_depth_most": f"{depth}: the most either depth reaches",
        "racecar.replay_depth_ramp_from_steps": f"{depth}: where the ramp starts, in real steps "
                                                "at 1 trace per step",
        "racecar.replay_depth_ramp_to_steps": f"{depth}: where it ends, likewise",
        "racecar.replay_depth_ramp_exponent": f"{depth}: the ramp's points scale as "
                                              "n_mcts^-exponent",
    }


def refit_racecar(profile_path, training, acting, depth):
    """Writes the RaceCar section, its sources and the description into an
    existing profile, leaving every other number as it is (the training
    costs are checked to be the profile's)."""
    profile = json.loads(profile_path.read_text())
    default = profile["costs"]["default"]
    for key in ("update_s", "training_call_s"):
        if default[key] != sig4(training[key]):
            sys.exit(f"{profile_path}: default.{key} {default[key]} is not this fit's "
                     f"{sig4(training[key])}; regenerate the whole profile")
    profile["costs"]["racecar"] = racecar_section(acting, depth)
    profile["sources"] = {k: v for k, v in profile["sources"].items()
                          if not k.startswith("racecar.")}
    profile["sources"].update(racecar_sources(acting))
    profile["description"] = describe(profile["costs"])
    profile_path.write_text(json.dumps(profile, indent=2) + "\n")
    print(f"\nwrote the racecar section into {profile_path}")


def python_sources(env):
    """Where a classic-control section's numbers come from."""
    what = {"default": "CartPole", "cartpole": "CartPole", "mountaincar": "MountainCar",
            "acrobot": "Acrobot"}[env]
    measured = "scripts/fit_paper2019.py: median CPU time, pure-Python gym 0.26 copy"
    prefix = f"{measured} of {what}" + (" (default = CartPole)" if env == "default" else "")
    src = {
        f"{env}.trace_s": f"{prefix}: copy.deepcopy(env) + new node's Python objects",
        f"{env}.search_step_s": f"{prefix}: env.step + UCT selection + backup per level",
        f"{env}.real_step_s": (f"{prefix}: root results, np.random.choice, env.step, "
                               "forward check, checkpoint deepcopy"),
        f"{env}.episode_s": f"{prefix}: env.reset()",
    }
    if env != "default":
        src[f"{env}.replay_path"] = "the original deep-copies the env at the root each trace"
    return src


def add_python_env(profile_path, env):
    """Measures one classic-control environment and writes its section (and
    sources) into an existing profile, leaving every other number as it is.

    The profile's CartPole section was measured on another machine, so
    CartPole is measured again beside the new environment and each of the new
    costs is scaled by the shipped CartPole cost over the one measured now:
    the new section is priced on the machine the others were."""
    profile = json.loads(profile_path.read_text())
    measured = measure_python(("cartpole", env))
    report_python(measured, None, None)
    shipped, now = profile["costs"]["cartpole"], python_section(measured["cartpole"])
    section = python_section(measured[env])
    scale = {k: shipped[k] / now[k] for k, v in now.items() if not isinstance(v, bool)}
    print("scaled by the shipped over this machine's CartPole costs: " +
          ", ".join(f"{k} x{v:.3f}" for k, v in scale.items()))
    profile["costs"][env] = rounded({k: v * scale.get(k, 1) if not isinstance(v, bool) else v
                                     for k, v in section.items()})
    profile["sources"].update(python_sources(env))
    for key in scale:
        profile["sources"][f"{env}.{key}"] += (
            ", scaled by the shipped cartpole." + key + " over cartpole's measured beside it")
    profile_path.write_text(json.dumps(profile, indent=2) + "\n")
    print(f"\nwrote the {env} section into {profile_path}")


# ---------------------------------------------------------------- report

def report_training(fit, rows, adaptive_rows):
    print("== Training fit (RaceCar, fixed n_mcts, duplicates dropped) ==")
    print(f"update_s        = {fit['update_s']:.5g} s per minibatch update")
    print(f"training_call_s = {fit['training_call_s']:.5g} s per call (x2 per episode)")
    print(f"R^2 = {fit['r2']:.4f}, median relative error = {fit['mre']:.2%} ({len(rows)} rows)")
    held = fit_quality([training_model_s(fit, r["n_updates"]) for r in adaptive_rows],
                       [r["training_s"] for r in adaptive_rows])
    print(f"held-out adaptive rows: R^2 = {held[0]:.4f}, median relative error = {held[1]:.2%}")
    print("training share of total time   data    model")
    for n in FIXED_N_MCTS:
        sub = [r for r in rows if r["n_mcts"] == str(n)]
        acting = sum(r["acting_s"] for r in sub)
        data = sum(r["training_s"] for r in sub)
        model = sum(training_model_s(fit, r["n_updates"]) for r in sub)
        print(f"  n_mcts {n:4d}                  {data / (acting + data):6.2%}  "
              f"{model / (acting + model):6.2%}")


def report_acting(fit, depth_of):
    print("\n== Acting fit (RaceCar) ==")
    print(f"fitted on episodes < {EARLY_EPISODES} at the uninformed-search depth:")
    for n in FIXED_N_MCTS:
        print(f"  n_mcts {n:4d}: mean depth {depth_of(n, 0):.3f}")
    print(f"fixed per-trace cost = {fit['fixed_trace_s']:.5g} s (evaluation + restore + bookkeeping)")
    print(f"search_step_s = real_step_s = {fit['search_step_s']:.5g} s per PyBullet step")
    print(f"episode_s     = {fit['episode_s']:.5g} s (intercept {fit['intercept']})")
    print(f"R^2 = {fit['r2']:.4f}, median relative error = {fit['mre']:.2%} "
          f"({fit['rows']} rows fitted)")
    if min(fit["fixed_trace_s"], fit["search_step_s"], fit["episode_s"]) < 0:
        print("WARNING: a fitted acting cost is negative")


def window_name(lo, hi):
    return f"{lo}-{hi}" if hi < 10**6 else f"{lo}+"


def report_depths(acting, depth, rows, ponder_table):
    """Median implied depth per window beside the fitted ramp's and, with
    --depths, Ponder's measured mean depth."""
    print("\n== The original's depth over a run ==")
    print("fitted: " + ", ".join(f"{k} {v:.4g}" for k, v in replay_depth_keys(depth).items()))
    print("mean depth per window of episodes: original (implied by the costs) / fitted ramp"
          + (" / Ponder (--depths)" if ponder_table else ""))
    print("  n_mcts " + "".join(f"{window_name(lo, hi):>20}" for lo, hi in WINDOWS))
    for n in FIXED_N_MCTS:
        cells = []
        for lo, hi in WINDOWS:
            sub = [r for r in rows if r["n_mcts"] == str(n) and lo <= r["episode"] < hi]
            if not sub:
                cells.append(f"{'-':>20}")
                continue
            cell = (f"{statistics.median(implied_depth(r, acting) for r in sub):.2f} / "
                    f"{statistics.median(float(replay_mean_depth(depth, n, r['episode'])) for r in sub):.2f}")
            ponder = [d for e, d in (ponder_table or {}).get(n, []) if lo <= e < hi]
            if ponder:
                cell += f" / {statistics.median(ponder):.2f}"
            cells.append(f"{cell:>20}")
        print(f"  {n:6d} " + "".join(cells))


def report_windows(rows, acting, training, depth):
    print("\n== Per-episode charge (acting + training s), median per window: "
          f"model / original (target within {WINDOW_TARGET:.0%}) ==")
    print("  n_mcts " + "".join(f"{window_name(lo, hi):>22}" for lo, hi in WINDOWS))
    cells = {}
    for n_mcts, window, mask, recorded in window_groups(rows):
        sub = [r for r, m in zip(rows, mask) if m]
        model = statistics.median(float(episode_charge_s(acting, training, depth, n_mcts,
                                                         r["episode"], r["n_updates"]))
                                  for r in sub)
        err = model / recorded - 1.0
        flag = "!" if abs(err) > WINDOW_TARGET else " "
        cells[(n_mcts, window)] = f"{model:.1f}/{recorded:.1f} {err:+.1%}{flag}"
    for n in FIXED_N_MCTS:
        print(f"  {n:6d} " + "".join(f"{cells.get((n, w), '-'):>22}" for w in WINDOWS))


def report_validation(all_rows, kept_rows, acting, training, depth):
    print(f"\n== Validation: episodes completed by {BUDGET_S:.0f} s "
          f"(target within {VALIDATION_TARGET:.0%}) ==")
    print("  n_mcts  runs (episodes)          data mean  model   error   "
          "train share data / model")
    for n in FIXED_N_MCTS:
        runs = recorded_runs(all_rows, kept_rows, n)
        episodes, share = simulate_run(n, acting, training, depth)
        data_eps = statistics.fmean(e for e, _ in runs.values())
        data_share = statistics.fmean(s for _, s in runs.values())
        err = episodes / data_eps - 1.0
        per_run = ", ".join(f"r{run}:{e}" for run, (e, _) in runs.items())
        flag = "" if abs(err) <= VALIDATION_TARGET else "  MISS"
        print(f"  {n:6d}  {per_run:24s} {data_eps:9.1f}  {episodes:5d}  {err:+6.1%}   "
              f"{data_share:6.2%} / {share:6.2%}{flag}")


def finished_runs(sweep):
    """{n_mcts: [(seed, summary, per-episode charges)]} of a Ponder RaceCar
    sweep's finished fixed runs. An episode's charge is the step of the
    modeled clock (episodes.csv time_s) from the previous episode's end: its
    acting and the previous episode's training."""
    runs = {}
    for path in sorted((sweep / sweep_files.RUNS).iterdir()):
        if not (path / run_files.SUMMARY_JSON).exists():
            continue
        summary = run_files.read_summary(path)
        times = [float(e["time_s"]) for e in run_files.read_episodes(path)]
        charges = [t - before for t, before in zip(times, [0.0] + times[:-1])]
        runs.setdefault(summary["n_mcts"], []).append((summary["seed"], summary, charges))
    return runs


def report_check(sweep, all_rows, kept_rows, rows):
    """A Ponder sweep's per-episode charges and episode counts against the
    original's recorded ones, and its final performance."""
    runs = finished_runs(sweep)
    print(f"\n== {sweep}: per-episode charge, median per window: Ponder / original "
          f"(target within {WINDOW_TARGET:.0%}) ==")
    print("  n_mcts seeds " + "".join(f"{window_name(lo, hi):>22}" for lo, hi in WINDOWS))
    recorded = {(n, w): median for n, w, _, median in window_groups(rows)}
    for n in sorted(runs):
        cells = []
        for lo, hi in WINDOWS:
            charges = [c for _, _, run in runs[n] for c in run[lo:hi]]
            if not charges or (n, (lo, hi)) not in recorded:
                cells.append(f"{'-':>22}")
                continue
            ponder, original = statistics.median(charges), recorded[(n, (lo, hi))]
            err = ponder / original - 1.0
            flag = "!" if abs(err) > WINDOW_TARGET else " "
            cells.append(f"{ponder:.1f}/{original:.1f} {err:+.1%}{flag}".rjust(22))
        seeds = ",".join(str(seed) for seed, _, _ in runs[n])
        print(f"  {n:6d} {seeds:>5} " + "".join(cells))
    print(f"\nepisodes completed by {BUDGET_S:.0f} s: Ponder (per seed) / original (per run)")
    for n in sorted(runs):
        ponder = [summary["episodes"] for _, summary, _ in runs[n]]
        original = [e for e, _ in recorded_runs(all_rows, kept_rows, n).values()]
        err = statistics.fmean(ponder) / statistics.fmean(original) - 1.0
        flag = "" if abs(err) <= VALIDATION_TARGET else "  MISS"
        print(f"  n_mcts {n:4d}: {statistics.fmean(ponder):6.1f} {ponder} / "
              f"{statistics.fmean(original):6.1f} {original}  {err:+.1%}{flag}")
    print("\nfinal performance (mean return over the last 15% of the budget), mean +- s.e. "
          "over seeds")
    for n in sorted(runs):
        finals = [summary["final_performance"] for _, summary, _ in runs[n]]
        se = statistics.stdev(finals) / math.sqrt(len(finals)) if len(finals) > 1 else float("nan")
        print(f"  n_mcts {n:4d}: {statistics.fmean(finals):7.2f} +- {se:.2f}  "
              f"({', '.join(f'{f:.2f}' for f in finals)})")


def report_python(measured, racecar_node_s, evaluation_s):
    print("\n== Python measurements (CPU-time medians, this machine) ==")
    for env, m in measured.items():
        print(f"  {env}: " + ", ".join(f"{k[:-2]} {v * 1e6:.2f} us" for k, v in m.items()))
    if racecar_node_s is None:
        return
    print(f"  racecar: new_node (9 actions) {racecar_node_s * 1e6:.2f} us")
    lo, hi = EVALUATION_RANGE
    print(f"evaluation_s = {evaluation_s:.5g} s ({SESSION_CALLS_PER_EVALUATION} forward-only "
          f"session calls at {FORWARD_SHARE_OF_UPDATE:.3g} of a fitted update each; least "
          f"certain, range x{lo:g}..x{hi:g})")


# ---------------------------------------------------------------- main

def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--timings", type=Path, default=DEFAULT_TIMINGS,
                        help="paper_racecar_timings.csv (default: %(default)s)")
    parser.add_argument("--depths", type=Path,
                        help="CSV n_mcts,episode,mean_depth or a Ponder RaceCar sweep folder: "
                        "Ponder's measured depths, shown beside the original's")
    parser.add_argument("--write", type=Path, help="write the profile JSON here "
                        "(default: print it)")
    parser.add_argument("--add-env", choices=sorted(PYTHON_ENVS),
                        help="only measure this classic-control environment and write its "
                        "section into the existing profile --write names")
    parser.add_argument("--check", type=Path, metavar="SWEEP",
                        help="compare a Ponder RaceCar sweep's per-episode charges, episode "
                        "counts and final performance with the original's; writes nothing")
    parser.add_argument("--racecar", action="store_true",
                        help="only refit the RaceCar section of the existing profile --write "
                        "names (no Python measurements)")
    args = parser.parse_args()
    if (args.add_env or args.racecar) and not args.write and not args.check:
        parser.error("--add-env and --racecar need --write PROFILE")
    return args


def main():
    args = parse_args()
    if args.add_env:
        add_python_env(args.write, args.add_env)
        return
    all_rows = load_timings(args.timings)
    kept = drop_duplicates(all_rows)
    rows = fixed_rows(kept)

    training = fit_training(rows)
    report_training(training, rows, [r for r in kept if r["n_mcts"] == "adaptive"])

    uninformed_depth = proxy_depth_lookup()
    acting = fit_acting([r for r in rows if r["episode"] < EARLY_EPISODES], uninformed_depth,
                        free_intercept=True)
    report_acting(acting, uninformed_depth)
    depth, _ = fit_replay_depth(rows, acting, training)
    report_depths(acting, depth, rows, load_depth_table(args.depths) if args.depths else None)
    report_windows(rows, acting, training, depth)
    report_validation(all_rows, kept, acting, training, depth)
    if args.check:
        report_check(args.check, all_rows, kept, rows)
        return
    if args.racecar:
        refit_racecar(args.write, training, acting, depth)
        return

    measured = measure_python()
    racecar_node_s = measure_racecar_node_s()
    evaluation_s = SESSION_CALLS_PER_EVALUATION * FORWARD_SHARE_OF_UPDATE * training["update_s"]
    report_python(measured, racecar_node_s, evaluation_s)

    profile = build_profile(training, acting, depth, evaluation_s, measured)
    text = json.dumps(profile, indent=2) + "\n"
    if args.write:
        args.write.parent.mkdir(parents=True, exist_ok=True)
        args.write.write_text(text)
        print(f"\nwrote {args.write}")
    else:
        print("\n" + text, end="")


if __name__ == "__main__":
    main()
