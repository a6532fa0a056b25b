"""``RHESVectorEnv``: many cars advanced in one compiled call, and ``as_sb3`` for stable-baselines3.

``gym.make_vec("RHES-v0", num_envs=64)`` returns it (the ids' ``vector_entry_point``). Each car is an
``RHESEnv`` of the same kwargs in all that it observes, is rewarded and is told: the same compiled step
(``rhes_gym.engine``), the same episode draws from its own generator, seeded ``s + i`` by ``reset(seed=s)``,
so car i is bitwise the single env ``gym.make(id).reset(seed=s + i)`` driven by the same actions, resets
included. Each car terminates or truncates on its own and is reset at its next step (Gymnasium's default
next-step autoreset; ``autoreset_mode=AutoresetMode.SAME_STEP`` resets it in the same step and reports the
final observation and info in ``infos["final_obs"]`` and ``infos["final_info"]``).

Threads: ``num_threads`` (default: the machine's cores, at most ``NUMBA_NUM_THREADS``) run the cars' steps.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import layout as L
from . import validation as V
from .env import MAX_EPISODE_STEPS, RHESEnv
from .readout import Readout, batch_step_info

MAX_BATCH_BYTES = 8 * 2**30  # the work limit of a batch: its cars' states and road tables (8 GiB)
STATE_BYTES = 4096  # a car's state, inputs, integrals and results, in bytes (its road table comes on top)


def _available_threads() -> int:
    import numba

    return int(numba.config.NUMBA_NUM_THREADS)


class RHESVectorEnv(VectorEnv):
    """``num_envs`` RHES cars with the kwargs of ``RHESEnv`` (module docstring). Observations, rewards,
    terminations and truncations are arrays with a row per car; infos a dict of arrays with ``_key`` masks,
    as Gymnasium's vector envs give them. ``render()`` draws car ``render_car`` (default 0)."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": ["rgb_array"], "render_fps": 100}

    def __init__(self, num_envs: int = 1, num_threads: int | None = None, autoreset_mode=AutoresetMode.NEXT_STEP,
                 max_episode_steps: int | None = MAX_EPISODE_STEPS, render_car: int = 0, **kwargs):
        n = V.integer("num_envs", num_envs, 1)
        if kwargs.get("solver", "fast") != "fast":
            raise ValueError(f"solver = {kwargs['solver']!r} is not valid for the batched env, which runs the fast "
                             "solver only; use gym.make(id, solver='reference') or make_vec(..., "
                             "vectorization_mode='sync') for the reference")
        if kwargs.get("render_mode") not in (None, "rgb_array"):
            raise ValueError(f"render_mode = {kwargs['render_mode']!r} is not valid for the batched env; choose "
                             "'rgb_array' (render_car picks the car)")
        self.proto = RHESEnv(**kwargs)  # validates every kwarg and holds what all cars share
        per_car = STATE_BYTES + 24 * self.proto.road_table_points()
        if n * per_car > MAX_BATCH_BYTES:
            raise V.work_limit_error("num_envs", num_envs, "", f"about {n * per_car / 2**30:.1f} GiB of car states and "
                                     f"road tables ({per_car / 2**20:.2f} MiB a car)",
                                     f"{MAX_BATCH_BYTES / 2**30:g} GiB ({MAX_BATCH_BYTES // per_car:,} such cars)",
                                     "run several batches or shorter episodes")
        if not isinstance(autoreset_mode, AutoresetMode) or autoreset_mode == AutoresetMode.DISABLED:
            raise ValueError(f"autoreset_mode = {autoreset_mode!r} is not valid; choose AutoresetMode.NEXT_STEP or "
                             "AutoresetMode.SAME_STEP")
        limit = _available_threads()
        threads = limit if num_threads is None else V.integer("num_threads", num_threads, 1, limit)
        self.num_envs, self.num_threads = n, threads
        self.render_car = V.integer("render_car", render_car, 0, n - 1)
        self.max_episode_steps = None if max_episode_steps is None else V.integer("max_episode_steps",
                                                                                   max_episode_steps, 1)
        self.metadata = {**self.metadata, "autoreset_mode": autoreset_mode, "render_fps": round(1.0 / self.proto.dt)}
        self.render_mode = kwargs.get("render_mode")
        self.single_observation_space = self.proto.observation_space
        self.single_action_space = self.proto.action_space
        self.observation_space = batch_space(self.single_observation_space, n)
        self.action_space = batch_space(self.single_action_space, n)
        self.cars = self.proto.make_cars(n, parallel=True)
        self._rngs = [None] * n
        self._episodes = [None] * n
        self._pending = np.zeros(n, dtype=bool)  # done at the last step: reset at this one (next-step mode)
        self._steps = np.zeros(n, dtype=np.int64)
        self._readout = Readout(n, len(self.proto.sensor_names), self.proto.obs_noise, self.proto.obs_delay)
        self._started = False
        self._obs = np.zeros(self.observation_space.shape, dtype=np.float32)  # the last observations returned

    # ------------------------------------------------------------------------------------------- reset
    def reset(self, *, seed=None, options=None):
        """Reset every car: car i from ``seed + i``, or from ``seed[i]`` when ``seed`` is a sequence of
        ``num_envs`` seeds (as Gymnasium's SyncVectorEnv takes them), or from its own generator's next draws.
        ``options["reset_mask"]`` (a bool array, one entry per car; Gymnasium's partial reset) resets only the
        cars it marks; the others keep their episode and their last observation."""
        mask = None
        if isinstance(options, dict) and "reset_mask" in options:
            options = dict(options)
            mask = self._reset_mask(options.pop("reset_mask"))
        seeds = self._seeds(seed)
        options = self.proto.check_options(options)
        cars = self.cars.all_cars if mask is None else np.flatnonzero(mask)
        super().reset(seed=None if seeds is None else seeds[int(cars[0])])
        if seeds is not None:
            for i in cars:
                self._rngs[i] = seeding.np_random(seeds[i])[0]
        elif self._rngs[0] is None:
            self._rngs = [seeding.np_random(None)[0] for _ in range(self.num_envs)]
        self._reset_cars(cars, options)
        self._pending[cars] = False
        self._started = True
        infos = self._reset_infos(cars)
        obs = self._obs.copy() if mask is not None else np.zeros(self.observation_space.shape, dtype=np.float32)
        obs[cars] = self._observations(cars, fresh=True)
        self._obs = obs
        return obs.copy(), infos

    def episode(self, car: int):
        """Car ``car``'s current episode (``rhes_gym.env.Episode``: its speed, road, class, normalisers, end), as
        drawn at its last reset; ``reset(options={"road": ep.road, "speed": ep.speed, ...})`` drives it again."""
        i = V.integer("car", car, 0, self.num_envs - 1)
        if self._episodes[i] is None:
            raise RuntimeError("call reset() before episode(): no car has an episode yet")
        return self._episodes[i]

    def _reset_mask(self, mask) -> np.ndarray:
        """A partial reset's mask, checked: one bool per car, at least one set, after a full reset."""
        m = np.asarray(mask)
        if m.dtype != np.bool_ or m.shape != (self.num_envs,):
            raise ValueError(f"options['reset_mask'] must be a bool array of shape ({self.num_envs},), one entry per "
                             f"car; got {m.dtype} of shape {m.shape}")
        if not m.any():
            raise ValueError("options['reset_mask'] marks no car; mark at least one")
        if not self._started and not m.all():
            raise ValueError("options['reset_mask']: the first reset must reset every car (no car has an episode)")
        return m

    def _seeds(self, seed) -> list[int] | None:
        """Each car's seed, checked before anything is reset."""
        if seed is None:
            return None
        if isinstance(seed, (list, tuple, np.ndarray)):
            if len(seed) != self.num_envs:
                raise ValueError(f"seed has {len(seed)} entries; give one per car ({self.num_envs}) or one int")
            return [V.seed(s, f"seed[{i}]") for i, s in enumerate(seed)]
        seed = V.seed(seed)
        return [seed + i for i in range(self.num_envs)]

    def _reset_cars(self, cars: np.ndarray, options: dict) -> None:
        """Draw, place and warm up the given cars (the warm-up in one compiled call)."""
        n_w, t_w = np.zeros(cars.size, dtype=np.int64), np.zeros(cars.size)
        for k, i in enumerate(cars):
            ep = self.proto.draw_episode(self._rngs[i], options)
            self._episodes[i] = ep
            self.proto.place_car(self.cars, i, ep)
            n_w[k], t_w[k] = self.proto.warmup_schedule(ep.speed)
        self._set_threads()
        ok = self.cars.start(cars, n_w, t_w)
        self._steps[cars] = 0
        if not ok.all():
            i = int(cars[np.argmin(ok)])
            raise self.proto.unstartable(f"car {i}: fast solver: step size collapsed at t = "
                                         f"{self.cars.SC[i, L.SC_T]:.6f} s")

    def _reset_infos(self, cars) -> dict:
        eps = [self._episodes[i] for i in range(self.num_envs)]
        mask = np.zeros(self.num_envs, dtype=bool)
        mask[cars] = True
        out = {"road_class": np.array([e.road_class for e in eps], dtype=object), "_road_class": mask,
               "speed_mps": np.array([e.speed for e in eps]), "_speed_mps": mask.copy(),
               "road_length_m": np.array([e.road.length for e in eps]), "_road_length_m": mask.copy()}
        if self.proto.randomize:
            out["randomized"] = self._randomized(cars)
            out["_randomized"] = mask.copy()
        return out

    def _randomized(self, cars) -> dict:
        """The drawn parameters of the given cars' episodes, a dict of arrays with ``_key`` masks."""
        mask = np.zeros(self.num_envs, dtype=bool)
        mask[cars] = True
        out = {}
        for key in self.proto.randomize:
            out[key] = np.array([ep.drawn[key] for ep in self._episodes])
            out["_" + key] = mask.copy()
        return out

    # -------------------------------------------------------------------------------------------- step
    def step(self, actions):
        if not self._started:
            raise RuntimeError("call reset() before step()")
        a = self.proto.check_actions(actions, self.num_envs)  # the whole batch, before any car moves
        pending = np.flatnonzero(self._pending)
        if pending.size:  # next-step autoreset: these cars start their next episode instead of stepping
            self._reset_cars(pending, {})
        moving = np.flatnonzero(~self._pending)
        self._set_threads()
        self.cars.step(moving, a)
        self._steps[moving] += 1
        info = self.cars.INFO
        rewards = info[:, L.I_REWARD].copy()
        terminated = info[:, L.I_CODE] != L.T_NONE
        truncated = (info[:, L.I_TRUNC] > 0.0) & ~terminated
        if self.max_episode_steps is not None:  # the registered TimeLimit, a safety cap only
            truncated |= (self._steps >= self.max_episode_steps) & ~terminated
        rewards[pending] = 0.0
        terminated[pending] = truncated[pending] = False
        obs = self._observations(np.arange(self.num_envs), fresh=self._pending)
        infos = self._step_infos(moving, pending)
        done = terminated | truncated
        if self.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP and done.any():
            final = np.empty(self.num_envs, dtype=object)  # filled one by one: np.array of equal-shape arrays
            for i in np.flatnonzero(done):                 # would make a 2-D object array of scalars
                final[i] = obs[i].copy()
            infos["final_obs"] = final
            infos["_final_obs"] = done.copy()
            infos["final_info"] = {k: v for k, v in infos.items() if k != "final_obs"}
            infos["_final_info"] = done.copy()
            ended = np.flatnonzero(done)
            self._reset_cars(ended, {})
            obs[ended] = self._observations(ended, fresh=True)
            if self.proto.randomize:
                infos["randomized"], infos["_randomized"] = self._randomized(ended), done.copy()
            done = np.zeros_like(done)
        self._pending = done
        self._obs = obs.copy()  # what a partial reset returns for the cars it leaves alone
        return obs, rewards, terminated, truncated, infos

    def _step_infos(self, moving: np.ndarray, pending: np.ndarray) -> dict:
        """The infos of a step as Gymnasium's vector envs give them (``readout.batch_step_info``); the cars that
        were reset at this step hold their reset info."""
        out = batch_step_info(self.cars.INFO, moving, self.proto.reward_spec.mode, self._episodes)
        if pending.size:  # the cars reset at this step report their reset info, as the single env's reset does
            for i in pending:
                ep = self._episodes[i]
                out["road_class"][i], out["_road_class"][i] = ep.road_class, True
                out["speed_mps"][i], out["_speed_mps"][i] = ep.speed, True
            length = np.zeros(self.num_envs)
            length[pending] = [self._episodes[i].road.length for i in pending]
            mask = np.zeros(self.num_envs, dtype=bool)
            mask[pending] = True
            out["road_length_m"], out["_road_length_m"] = length, mask
            if self.proto.randomize:
                out["randomized"], out["_randomized"] = self._randomized(pending), mask.copy()
        return out

    def _observations(self, cars, fresh) -> np.ndarray:
        """The given cars' observations as the single env builds them (``readout.Readout``, each car's own
        noise generator). ``fresh``: True, or a mask over all cars, for the cars whose episode starts here."""
        return self._readout.observe(self.cars.OBS, cars, self._rngs, fresh)

    def _set_threads(self) -> None:
        if self.cars.engine == "c":
            self.cars.threads = self.num_threads
            return
        import numba

        if numba.get_num_threads() != self.num_threads:
            numba.set_num_threads(self.num_threads)

    # ------------------------------------------------------------------------------------------- other
    def render(self):
        """A frame of car ``render_car`` (``render_mode="rgb_array"``)."""
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array'")
            return None
        from .render import car_frame

        i = self.render_car
        ep = self._episodes[i]
        frame, self._fig = car_frame(self.cars.X[i], float(self.cars.SC[i, L.SC_T]), ep.road, ep.speed,
                                     ep.road_class, None, getattr(self, "_fig", None))
        return frame

    def close_extras(self, **kwargs) -> None:
        fig = getattr(self, "_fig", None)
        if fig is not None:
            import matplotlib.pyplot as plt

            plt.close(fig)
            self._fig = None

    def __repr__(self) -> str:
        return f"RHESVectorEnv(num_envs={self.num_envs}, num_threads={self.num_threads})"


def make(num_envs: int = 1, **kwargs) -> RHESVectorEnv:
    """The ids' ``vector_entry_point``."""
    return RHESVectorEnv(num_envs=num_envs, **kwargs)


# the step infos SB3 sees: what the training code reads (power, the ride constraint's ride and its class)
SB3_INFO_KEYS = ("power_w", "body_accel_rms_mps2", "road_power_w", "passive_accel_rms_mps2", "road_class")


def as_sb3(venv: RHESVectorEnv, info_keys=SB3_INFO_KEYS):
    """The batched env as a stable-baselines3 ``VecEnv``: SB3's same-step reset, a list of info dicts (the
    ``info_keys`` of every step, and at an episode's end ``terminal_observation``, ``TimeLimit.truncated``, the
    termination and the ledger). stable-baselines3 is imported here, not before: a clear error without it."""
    try:
        from stable_baselines3.common.vec_env.base_vec_env import VecEnv as SB3VecEnv
    except ImportError:
        raise ImportError("rhes_gym.vector.as_sb3 needs stable-baselines3: pip install -e '.[rl]'") from None
    env = getattr(venv, "unwrapped", venv)
    if not isinstance(env, RHESVectorEnv):
        raise TypeError(f"venv = {venv!r} must be an RHESVectorEnv (gym.make_vec(id, num_envs=n))")
    env.metadata = {**env.metadata, "autoreset_mode": AutoresetMode.SAME_STEP}
    return _sb3_class(SB3VecEnv)(env, tuple(info_keys))


def _sb3_class(base):
    class RHESSB3VecEnv(base):
        """``RHESVectorEnv`` behind stable-baselines3's ``VecEnv`` (``as_sb3``)."""

        def __init__(self, env: RHESVectorEnv, info_keys: tuple):
            self.env, self.info_keys = env, info_keys
            super().__init__(env.num_envs, env.single_observation_space, env.single_action_space)
            self.metadata = env.metadata
            self._actions = None

        def reset(self):
            seed = self._seeds[0] if self._seeds and self._seeds[0] is not None else None
            options = self._options[0] if self._options and self._options[0] else None
            obs, infos = self.env.reset(seed=seed, options=options)
            self.reset_infos = [{"road_class": infos["road_class"][i], "speed_mps": infos["speed_mps"][i]}
                                for i in range(self.num_envs)]
            self._reset_seeds()
            self._reset_options()
            return obs

        def step_async(self, actions):
            self._actions = actions

        def step_wait(self):
            obs, rewards, term, trunc, infos = self.env.step(self._actions)
            values = [infos[k] if infos[k].dtype == object else infos[k].tolist() for k in self.info_keys]
            out = ([dict(zip(self.info_keys, row)) for row in zip(*values)] if values  # a car's values, a row
                   else [{} for _ in range(self.num_envs)])
            done = term | trunc
            for i in np.flatnonzero(done):
                d = out[i]
                d["terminal_observation"] = infos["final_obs"][i]
                d["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
                final = infos["final_info"]
                for key in ("termination", "ledger_residual_rel", "ledger_road_work_j", "ledger_regenerated_j"):
                    if key in final and final["_" + key][i]:
                        d[key] = final[key][i]
            return obs, rewards.astype(np.float32), done, out

        def close(self):
            self.env.close()

        def get_attr(self, attr_name, indices=None):
            return [getattr(self.env.proto, attr_name)] * len(list(self._get_indices(indices)))

        def set_attr(self, attr_name, value, indices=None):
            raise AttributeError(f"the cars of an RHESVectorEnv share their settings; {attr_name!r} cannot be set per car")

        def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
            return [getattr(self.env.proto, method_name)(*method_args, **method_kwargs)
                    for _ in self._get_indices(indices)]

        def env_is_wrapped(self, wrapper_class, indices=None):
            return [False] * len(list(self._get_indices(indices)))

        def get_images(self):
            return [self.env.render()]

    return RHESSB3VecEnv
