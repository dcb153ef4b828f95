"""The sampler's recurrent cores, one registry: :data:`CORES` maps a config's ``core`` (``SamplerConfig.core``:
``"lstm"``, the default and the paper's, or ``"gru"``) to a :class:`CoreSpec`, which everything that builds or runs
a core reads, so that a new core is one entry here and a config choice:

- :meth:`CoreSpec.build`: the torch module :class:`StyleSampler <rsmt.models.sampler.StyleSampler>` holds (as
  ``lstm``, whatever the core, so that checkpoint keys stay ``lstm.*``): ``forward(x, state) -> (output, next
  state)`` and ``initial_state(batch)`` (zeros);
- :attr:`CoreSpec.state`: its state, one NamedTuple whose fields are the state tensors, each (B, H) (the LSTM's
  ``h`` and ``c``, the GRU's ``h``). Nothing outside ``models/`` looks inside it: the engine carries it from frame
  to frame, the folded step and the exported graphs name their state inputs after its fields (the ONNX inputs ``h``
  and ``c``, the outputs ``next_h`` and ``next_c``) and start them at zeros (:meth:`CoreSpec.state_shapes`);
- :attr:`CoreSpec.folded`: the core's folded form, as :class:`rsmt.export.fused.FusedStep` runs it (and so the ONNX
  step graph and :class:`rsmt.export.fused.FusedRunner`): ``folding(core)`` gives the input weight and the constant
  bias that the per-frame, per-transition and time-to-arrival contributions are folded from (rows in the folded
  order), ``Folded(core, input_weight)`` the module, ``forward(x, pre, *state) -> (output, next state tuple)`` with
  ``pre`` the tensors added to the input's contribution.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import torch
from torch import nn

from rsmt.errors import RsmtError

DEFAULT_CORE = "lstm"  # a config without a "core" key (every sampler trained before the choice) has this one


def frozen_linear(weight: torch.Tensor, bias: torch.Tensor | None = None) -> nn.Linear:
    """An nn.Linear (out × in) holding ``weight`` and ``bias`` (float64 in, float32 stored), without gradients: the
    layers of a folded form."""
    layer = nn.Linear(weight.shape[1], weight.shape[0], bias=bias is not None)
    with torch.no_grad():
        layer.weight.copy_(weight.float())
        if bias is not None:
            layer.bias.copy_(bias.float())
    return layer.requires_grad_(False)


# --- LSTM --------------------------------------------------------------------------------------------------------------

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


def _lstm_rows(w: torch.Tensor, hidden: int) -> torch.Tensor:
    """PyTorch's gate order (i, f, g, o) -> (i, f, o, g): one sigmoid over the first three."""
    i, f, g, o = w.split(hidden, dim=0)
    return torch.cat([i, f, o, g], dim=0)


class FoldedLSTM(nn.Module):
    """The folded form of :class:`LSTMCore`: gates reordered (i, f, o, g) so that one sigmoid covers three, the input
    and recurrent products one ``gates`` layer on ``[x, h]``, the rest of the gates' input (biases, the target's and
    the time-to-arrival's contributions) added as given. ``forward(x, pre, h, c)`` with ``pre`` a list of tensors
    added to the gates -> (output h, (h, c))."""

    @staticmethod
    def folding(core: LSTMCore) -> tuple[torch.Tensor, torch.Tensor]:
        """The core's input weight (4H, in) and constant bias (4H,), float64, in the folded gate order: what the
        per-frame, per-transition and time-to-arrival inputs' contributions are folded from."""
        H = core.hidden_size
        return _lstm_rows(core.weight_ih.double(), H), _lstm_rows((core.bias_ih + core.bias_hh).double(), H)

    def __init__(self, core: LSTMCore, input_weight: torch.Tensor):
        """``input_weight`` (4H, n): the weight of the per-frame input x, folded from :meth:`folding`'s."""
        super().__init__()
        self.H = core.hidden_size
        self.gates = frozen_linear(torch.cat([input_weight, _lstm_rows(core.weight_hh.double(), self.H)], 1))

    def forward(self, x, pre, h, c):
        gates = self.gates(torch.cat([x, h], 1))
        for p in pre:
            gates = gates + p
        sig, g = gates.split([3 * self.H, self.H], dim=1)
        i, f, o = torch.sigmoid(sig).split(self.H, dim=1)
        c = f * c + i * torch.tanh(g)
        h = o * torch.tanh(c)
        return h, (h, c)


# --- GRU ---------------------------------------------------------------------------------------------------------------

class GRUState(NamedTuple):
    """The GRU's hidden state, (B, H)."""

    h: torch.Tensor


class GRUCore(nn.GRUCell):
    """An ``nn.GRUCell`` whose state is one :class:`GRUState`: ``forward(x, state) -> (output, next state)``, the
    output being the next ``h``."""

    State = GRUState

    def initial_state(self, batch: int, device=None) -> GRUState:
        """Zeros (the exported graphs' runners start the state at zeros too)."""
        return GRUState(torch.zeros(batch, self.hidden_size, device=device))

    def forward(self, x: torch.Tensor, state: GRUState) -> tuple[torch.Tensor, GRUState]:
        h = super().forward(x, state.h)
        return h, GRUState(h)


class FoldedGRU(nn.Module):
    """The folded form of :class:`GRUCore` (PyTorch's gates (r, z, n): r, z = σ(W_i x + b_i + W_h h + b_h),
    n = tanh(W_in x + b_in + r ⊙ (W_hn h + b_hn)), h' = n + z ⊙ (h − n)): the input product ``input`` on x and the
    recurrent product ``hidden`` on h (two layers, since r multiplies the recurrent part of n alone), the rest of the
    input's contribution (the constant bias, the target's and the time-to-arrival's) added as given.
    ``forward(x, pre, h)`` -> (output h, (h,))."""

    @staticmethod
    def folding(core: GRUCore) -> tuple[torch.Tensor, torch.Tensor]:
        """The core's input weight (3H, in) and constant bias (3H,), float64: b_i, plus b_h for r and z (b_hn stays
        inside r ⊙ (...), in ``hidden``)."""
        H = core.hidden_size
        b_h = core.bias_hh.double().clone()
        b_h[2 * H:] = 0
        return core.weight_ih.double(), core.bias_ih.double() + b_h

    def __init__(self, core: GRUCore, input_weight: torch.Tensor):
        """``input_weight`` (3H, n): the weight of the per-frame input x, folded from :meth:`folding`'s."""
        super().__init__()
        self.H = H = core.hidden_size
        self.input = frozen_linear(input_weight)
        b_h = core.bias_hh.double().clone()
        b_h[:2 * H] = 0
        self.hidden = frozen_linear(core.weight_hh.double(), b_h)

    def forward(self, x, pre, h):
        gi, gh = self.input(x), self.hidden(h)
        for p in pre:
            gi = gi + p
        H = self.H
        r, z = torch.sigmoid(gi[:, :2 * H] + gh[:, :2 * H]).split(H, dim=1)
        n = torch.tanh(gi[:, 2 * H:] + r * gh[:, 2 * H:])
        h = n + z * (h - n)
        return h, (h,)


# --- the registry ------------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class CoreSpec:
    """One recurrent core: its module, its state and its folded form (see the module docstring)."""

    name: str
    module: type[nn.Module]  # built as module(input_size, hidden_size)
    folded: type[nn.Module]

    @property
    def state(self) -> type:
        """The state's NamedTuple (its fields: the state tensors, each (B, H))."""
        return self.module.State

    @property
    def state_names(self) -> tuple[str, ...]:
        """The state tensors' names, in order: the folded step's and the exported graphs' recurrent state inputs."""
        return tuple(self.state._fields)

    def state_shapes(self, hidden: int) -> dict[str, list[int]]:
        """Each state tensor's shape without the batch, for a core of ``hidden`` units."""
        return {n: [hidden] for n in self.state_names}

    def build(self, input_size: int, hidden_size: int) -> nn.Module:
        return self.module(input_size, hidden_size)


CORES: dict[str, CoreSpec] = {
    "lstm": CoreSpec("lstm", LSTMCore, FoldedLSTM),
    "gru": CoreSpec("gru", GRUCore, FoldedGRU),
}


def core_spec(name: str) -> CoreSpec:
    """The registered core of a config's ``core`` name; ValueError naming the known ones."""
    try:
        return CORES[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown recurrent core {name!r} (known: {', '.join(CORES)})") from None


def spec_of(core: nn.Module) -> CoreSpec:
    """The registered core of a sampler's recurrent module (by its class); RsmtError for a module of no registered
    core (it has no folded form to export)."""
    for spec in CORES.values():
        if type(core) is spec.module:
            return spec
    raise RsmtError(f"no folded form of the recurrent core {type(core).__name__}: not a core of rsmt.models.cores "
                    f"(known: {', '.join(CORES)})")


RecurrentState = tuple  # what StyleSampler.initial_state returns and step takes and returns: a core's State
