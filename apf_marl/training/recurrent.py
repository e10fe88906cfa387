"""The LSTM policy of ``algo: recurrent_ppo``: sb3-contrib's, with its training pass over whole sequences.

sb3-contrib's ``RecurrentActorCriticPolicy`` runs the LSTM one step at a time in Python whenever
a sequence holds an episode start, so that it can zero the state there.  In a PPO update every
sequence of the rollout buffer is cut at episode starts, so a start only ever falls on a
sequence's first step: zeroing the initial state of those sequences and running the LSTM over the
whole padded sequence at once computes the same outputs (the padding follows the real steps, and
an LSTM reads forward).  ``benchmarks/recurrent_update.py`` measures what that saves.
"""

from __future__ import annotations

import torch as th
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from torch import nn

__all__ = ["SequenceLstmPolicy"]


class SequenceLstmPolicy(RecurrentActorCriticPolicy):
    """``MlpLstmPolicy`` with one LSTM call per sequence batch where starts fall on first steps only."""

    @staticmethod
    def _process_sequence(
        features: th.Tensor,
        lstm_states: tuple[th.Tensor, th.Tensor],
        episode_starts: th.Tensor,
        lstm: nn.LSTM,
    ) -> tuple[th.Tensor, th.Tensor]:
        n_seq = lstm_states[0].shape[1]
        starts = episode_starts.reshape((n_seq, -1)).swapaxes(0, 1)  # (length, n_seq)
        if starts.shape[0] > 1 and th.any(starts[1:] != 0.0):  # a start inside a sequence: step by step
            return RecurrentActorCriticPolicy._process_sequence(features, lstm_states, episode_starts, lstm)
        keep = (1.0 - starts[0]).view(1, n_seq, 1)
        sequence = features.reshape((n_seq, -1, lstm.input_size)).swapaxes(0, 1)
        output, states = lstm(sequence, (keep * lstm_states[0], keep * lstm_states[1]))
        return th.flatten(output.transpose(0, 1), start_dim=0, end_dim=1), states
