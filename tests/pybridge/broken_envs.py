"""Python environments that break the contract Ponder relies on, one way
each, for the bridge's error tests and `ponder check-env`'s: each is the
pure-Python CartPole (cartpole_env.py) with one fault."""

import random

from cartpole_env import CartPole


class RaisesInStep(CartPole):
    """Raises on its `fail_at`-th step since it was made, mid-run."""
    fail_at = 300

    def __init__(self):
        super().__init__()
        self.steps_taken = 0

    def step(self, action):
        self.steps_taken += 1
        if self.steps_taken >= self.fail_at:
            raise RuntimeError(f"the pole broke at step {self.steps_taken}")
        return super().step(action)


class RaisesInReset(CartPole):
    def reset(self, seed=None, options=None):
        raise ValueError(f"no episode for seed {seed}")


class RaisesInInit(CartPole):
    def __init__(self):
        raise OSError("no display")


class RaisesInGetState(CartPole):
    def get_state(self):
        raise KeyError("state")


class RaisesInSetState(CartPole):
    def set_state(self, state):
        raise TypeError("cannot set")


class StepReturnsFour(CartPole):
    """The old gym API: (obs, reward, done, info)."""
    def step(self, action):
        obs, reward, terminated, _, info = super().step(action)
        return obs, reward, terminated, info


class StepReturnsShortObservation(CartPole):
    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        return obs[:3], reward, terminated, truncated, info


class StepReturnsTextReward(CartPole):
    def step(self, action):
        obs, _, terminated, truncated, info = super().step(action)
        return obs, "one", terminated, truncated, info


class NoTimeLimit(CartPole):
    max_episode_steps = None


class GymnasiumSpec(CartPole):
    """Declares its limit as a registered Gymnasium environment does."""
    max_episode_steps = None

    class spec:
        max_episode_steps = 321


class OnlyGetState(CartPole):
    set_state = None


class TwoDimensional(CartPole):
    def __init__(self):
        super().__init__()
        self.observation_space.shape = (2, 2)


class ForgetfulSetState(CartPole):
    """set_state restores the position but forgets the pole's velocity."""
    def set_state(self, state):
        x, x_dot, theta, _ = state
        self.state = (x, x_dot, theta, self.state[3])


class OutOfBounds(CartPole):
    """Observes the cart 10 m to the right of where it is, beyond the
    observation space's 4.8."""
    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        return ((obs[0] + 10.0,) + obs[1:], reward, terminated, truncated,
                info)


class NondeterministicReset(CartPole):
    """Ignores the seed: each reset draws from Python's global generator."""
    def reset(self, seed=None, options=None):
        self.state = tuple(random.uniform(-0.05, 0.05) for _ in range(4))
        return self.state, {}
