"""The road seeds, declared once: which ``reset(seed=...)`` roads each use plays, so no two uses share roads.

Held-out roads (scored, never trained or selected on) are ``HELD_OUT_SEED + offset + k``; training-side
roads (the fixed-setting sweeps that pick the best fixed setting, training's periodic evaluation, the
studies' selection roads) are ``TRAIN_SEED + offset + k``. RL training draws its roads from its own seeded
generators, which never produce these seeds' roads. ``OFFSETS`` names every use's offset and the number of
roads it may take; ``road_seed`` refuses a road beyond its use's block, so the blocks never overlap.
"""

from __future__ import annotations

HELD_OUT_SEED = 1_000_000
TRAIN_SEED = 2_000_000

# use: (offset, roads it may take); the blocks of one base never overlap (checked at import)
OFFSETS = {
    "evaluation": (0, 500),  # docs/evaluation (evaluate.py) and the authority study's screening
    "training_eval": (500, 500),  # training's periodic evaluation roads (TRAIN_SEED side)
    "ride_limit_base": (1_000, 1_000),  # the roads train.py --ride-limit picks its base rule on (TRAIN_SEED side)
    "robustness": (7_000, 3_000),  # the robustness study's held-out roads
    "authority_confirmation": (10_000, 10_000),  # the authority study's confirmation roads
    "front": (50_000, 50_000),  # the front study's held-out and selection roads
    "road_draw": (100_000, 2_000),  # studies.front.road_draw's fresh roads (both sides: two independent sets)
}


def _check_blocks() -> None:
    spans = sorted(OFFSETS.items(), key=lambda kv: kv[1][0])
    for (a, (oa, na)), (b, (ob, _)) in zip(spans, spans[1:]):
        if oa + na > ob:
            raise ValueError(f"road-seed blocks {a!r} ({oa}..{oa + na - 1}) and {b!r} (from {ob}) overlap")


_check_blocks()


def road_seed(use: str, k: int, held_out: bool = True) -> int:
    """The seed of road ``k`` of ``use`` (a key of ``OFFSETS``), held out or on the training side."""
    if use not in OFFSETS:
        raise ValueError(f"use = {use!r} is not a road-seed use; valid: {', '.join(OFFSETS)}")
    offset, n = OFFSETS[use]
    if not 0 <= k < n:
        raise ValueError(f"road k = {k!r} of {use!r} is outside its block [0, {n - 1}]")
    return (HELD_OUT_SEED if held_out else TRAIN_SEED) + offset + k


def offset(use: str) -> int:
    """The first seed of ``use``'s block above its base."""
    if use not in OFFSETS:
        raise ValueError(f"use = {use!r} is not a road-seed use; valid: {', '.join(OFFSETS)}")
    return OFFSETS[use][0]


def cycled_roads(use: str, classes, n: int, held_out: bool = False, start: int = 0) -> list[tuple[str, int]]:
    """``n`` roads of ``use``'s block from its road ``start`` on as (class, seed) pairs, the classes taken in turn
    (the list's road k is of ``classes[k % len(classes)]``); a road beyond the block is refused (``road_seed``)."""
    classes = list(classes)
    return [(classes[k % len(classes)], road_seed(use, start + k, held_out)) for k in range(n)]
