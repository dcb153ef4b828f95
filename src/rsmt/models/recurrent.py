"""The sampler's recurrent core and its state, as one object.

:class:`StyleSampler <rsmt.models.sampler.StyleSampler>` keeps its memory between frames in a
:data:`RecurrentState`: ``initial_state`` returns one, ``step`` takes one and returns the next. Nothing outside
``models/`` looks inside it: the engine carries it from frame to frame, the exported graphs name its fields (the
ONNX inputs ``h`` and ``c`` and the outputs ``next_h`` and ``next_c`` are :class:`LSTMState`'s field names) and start
it at zeros. Another core is a class here with the same three members (``State``, ``initial_state``, ``forward``),
plus its folded form in :mod:`rsmt.export.fused` (:data:`rsmt.export.fused.FOLDED_CORES`).
"""

from __future__ import annotations

from typing import NamedTuple

import torch
from torch import nn


class LSTMState(NamedTuple):
    """The LSTM's hidden and cell state, (B, H) each."""

    h: torch.Tensor
    c: torch.Tensor


class LSTMCore(nn.LSTMCell):
    """An ``nn.LSTMCell`` (the same parameters and checkpoint keys) whose state is one :class:`LSTMState`:
    ``forward(x, state) -> (output, next state)``, the output being the next ``h``."""

    State = LSTMState

    def initial_state(self, batch: int, device=None) -> LSTMState:
        """Zeros (the exported graphs' runners start the state at zeros too)."""
        z = torch.zeros(batch, self.hidden_size, device=device)
        return LSTMState(z, z.clone())

    def forward(self, x: torch.Tensor, state: LSTMState) -> tuple[torch.Tensor, LSTMState]:
        h, c = super().forward(x, (state.h, state.c))
        return h, LSTMState(h, c)


RecurrentCore = LSTMCore  # the sampler's core
RecurrentState = LSTMState  # what StyleSampler.initial_state returns and StyleSampler.step takes and returns
