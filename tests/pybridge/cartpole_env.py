"""gym 0.26's CartPole-v0 in pure Python, for Ponder's Python bridge.

Written from gym's formulas (gym/envs/classic_control/cartpole.py, Euler
integrator), with every expression grouped as there, so that its float64
arithmetic is gym's. Its reset draws from the generator Ponder's built-in
CartPole uses (std::mt19937_64 seeded with the reset seed, envs/seeding.h),
not numpy's, so that the same seed starts the same episode and the bridge
can be compared with the built-in bit for bit. It follows Gymnasium's Env
API by duck typing and needs no package:

  ponder rollout --env=python:tests/pybridge/cartpole_env.py:CartPole \\
      --seed=3 --actions=1,0,1
"""

import math

from mt19937_64 import Mt19937_64


class Discrete:
    def __init__(self, n):
        self.n = n


class Box:
    def __init__(self, low, high):
        self.low = low
        self.high = high
        self.shape = (len(low),)


class CartPole:
    gravity = 9.8
    masscart = 1.0
    masspole = 0.1
    total_mass = masspole + masscart
    length = 0.5  # half the pole's length
    polemass_length = masspole * length
    force_mag = 10.0
    tau = 0.02
    theta_threshold_radians = 12 * 2 * math.pi / 360
    x_threshold = 2.4

    # CartPole-v0's limit; Ponder truncates, the class never does.
    max_episode_steps = 200
    reward_range = (1.0, 1.0)

    def __init__(self):
        inf = float("inf")
        self.action_space = Discrete(2)
        self.observation_space = Box(
            (-2 * self.x_threshold, -inf, -2 * self.theta_threshold_radians,
             -inf),
            (2 * self.x_threshold, inf, 2 * self.theta_threshold_radians, inf))
        self.state = (0.0, 0.0, 0.0, 0.0)

    def reset(self, seed=None, options=None):
        rng = Mt19937_64(0 if seed is None else seed)
        self.state = tuple(rng.uniform(-0.05, 0.05) for _ in range(4))
        return self.state, {}

    def reset_to(self, state):
        self.state = tuple(float(value) for value in state)
        return self.state, {}

    def step(self, action):
        x, x_dot, theta, theta_dot = self.state
        force = self.force_mag if action == 1 else -self.force_mag
        costheta = math.cos(theta)
        sintheta = math.sin(theta)
        temp = (force + self.polemass_length * theta_dot**2 * sintheta
                ) / self.total_mass
        thetaacc = (self.gravity * sintheta - costheta * temp) / (
            self.length *
            (4.0 / 3.0 - self.masspole * costheta**2 / self.total_mass))
        xacc = temp - self.polemass_length * thetaacc * costheta / self.total_mass
        x = x + self.tau * x_dot
        x_dot = x_dot + self.tau * xacc
        theta = theta + self.tau * theta_dot
        theta_dot = theta_dot + self.tau * thetaacc
        self.state = (x, x_dot, theta, theta_dot)
        terminated = bool(x < -self.x_threshold or x > self.x_threshold
                          or theta < -self.theta_threshold_radians
                          or theta > self.theta_threshold_radians)
        return self.state, 1.0, terminated, False, {}

    # The state is an immutable tuple: a snapshot can hold it as it is.
    def get_state(self):
        return self.state

    def set_state(self, state):
        self.state = state


class DeepCopiedCartPole(CartPole):
    """The same without get_state/set_state: snapshots deep-copy it, as the
    paper's code did."""
    get_state = None
    set_state = None
