"""The train/evaluation split of reset seeds, built in so that no user has to remember it.

Evaluation resets episode k of a run seeded s with ``evaluation.episode_seed(s, k)``, a 32-bit
value, so every evaluation field comes from a reset seed in [0, 2³²). Training resets draw from
[2³², 2³³) instead (:func:`train_seed`): for a generated scenario such as ``monte_carlo_5km``
the fields a policy trains on and the fields it is scored on come from disjoint seed sets, by
construction rather than by chance.
"""

from __future__ import annotations

import numpy as np

__all__ = ["TRAIN_SEED_BASE", "is_train_seed", "train_seed"]

TRAIN_SEED_BASE = 2**32
"""Every training reset seed is at least this; every evaluation reset seed is below it."""


def train_seed(seed: int, env_index: int, episode: int) -> int:
    """Reset seed of training episode ``episode`` of sub-env ``env_index`` of a run seeded ``seed``."""
    state = np.random.SeedSequence([int(seed), int(env_index), int(episode), 0x7261696E]).generate_state(1)
    return TRAIN_SEED_BASE + int(state[0])


def is_train_seed(reset_seed: int) -> bool:
    """True if ``reset_seed`` lies in the training range."""
    return TRAIN_SEED_BASE <= int(reset_seed) < 2 * TRAIN_SEED_BASE
