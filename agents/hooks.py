"""What a study or a recipe may change in ``agents.training.train``: ``TrainingHooks``, whose defaults change
nothing. ``agents.ride_limit.RideLimitHooks`` (``train.py --ride-limit``) and the studies' hooks subclass it."""

from __future__ import annotations

from pathlib import Path


class TrainingHooks:
    """What a study may change in ``train`` (the defaults change nothing): wrap the vector env before
    VecNormalize, add algorithm arguments that are not written to the run's files (objects such as a replay
    buffer class), add callbacks, and score the periodic evaluations (which one is kept as the best model).
    ``by_road``: the evaluations handed to ``on_evaluation`` carry each road's RMS body acceleration
    (``rms_by_road_mps2``)."""

    by_road = False

    def wrap_venv(self, venv, run_dir: Path):
        return venv

    def algo_kwargs(self, run_dir: Path) -> dict:
        return {}

    def callbacks(self, run_dir: Path) -> list:
        return []

    def on_evaluation(self, evaluation: dict) -> None:
        """Called with each periodic evaluation (``evaluate_on_roads``'s result) before it is scored."""

    def score(self, evaluation: dict) -> float:
        """The figure the best model maximises; ``evaluation`` is ``evaluate_on_roads``'s result."""
        return evaluation["mean_reward"]

    def evaluate(self, run) -> dict:
        """The periodic evaluation: ``run(wrap, composes)`` plays the evaluation roads with the controller
        wrapped by ``wrap`` (``controller``'s role) and the action compositions ``composes`` (None: the env
        wrappers'; ``agents.policies``) and returns ``evaluate_on_roads``'s figures. A recipe that evaluates
        several ways (``agents.conditioned``: once a ride limit) calls it several times."""
        return run(self.controller, None)

    def controller(self, ctrl):
        """The controller the periodic evaluation drives (``ctrl``: the model behind its normaliser)."""
        return ctrl
