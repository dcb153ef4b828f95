"""The trainers' settings as dataclasses (saved in each run's ``config.json``), and their command-line options,
declared once: a field made with :func:`option` carries its help and its check, and ``rsmt train`` derives
``--field-name`` from it (:mod:`rsmt.commands.train`)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields

from rsmt.errors import RsmtError

# check name -> [(test, what the message says)], the first failing one reported
CHECKS = {
    "positive": [(lambda v: v > 0, "must be positive")],
    "non-negative": [(lambda v: v >= 0, "must be non-negative")],
    "steps": [(lambda v: v > 0, "must be a positive number of steps")],
    "share": [(lambda v: v >= 0, "must be non-negative"), (lambda v: v <= 1, "is a share, between 0 and 1")],
    "decay": [(lambda v: v >= 0, "must be non-negative"),
              (lambda v: v < 1, "is a decay per update, at least 0 and below 1")],
    "degrees": [(lambda v: v >= 0, "must be non-negative"), (lambda v: v <= 180, "is at most 180 degrees")],
}


def option(default, help: str, check: str | None = None, metavar: str | None = None):
    """A config field that is also an ``rsmt train`` option: ``help`` (its default is added), ``check`` (a key of
    :data:`CHECKS`), ``metavar``."""
    if check is not None and check not in CHECKS:
        raise ValueError(f"unknown check {check!r}")
    return field(default=default, metadata={"help": help, "check": check, "metavar": metavar})


def options(cls) -> list:
    """The fields of config class ``cls`` that are command-line options, in declaration order."""
    return [f for f in fields(cls) if "help" in f.metadata]


def flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def check_option(name: str, check: str | None, value) -> None:
    """A one-line error naming the option when ``value`` fails its check."""
    for test, what in CHECKS.get(check or "", []):
        if not test(value):
            raise RsmtError(f"{flag(name)} {what}, got {value}")


@dataclass
class TrainConfig:
    """Optimisation settings of the phase trainer (SGDR: cosine restarts; each model adds its own fields)."""

    steps: int = option(15000, "planned updates (sets the LR schedule)", "steps")
    batch_size: int = option(32, "windows per process and update", "positive")
    lr: float = option(1e-3, "peak learning rate", "positive")
    weight_decay: float = 1e-4
    restart_period: int = 1000  # first cosine cycle, in steps (SGDR's T_0)
    restart_mult: int = 2  # each cycle is this many times longer than the previous (T_mult)
    min_lr: float = 1e-5
    seed: int = option(0, "random seed (a resumed run keeps its own)")
    checkpoint_every: int = option(500, "updates between checkpoints", "steps")

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, d: dict) -> "TrainConfig":
        return cls(**d)


@dataclass
class RolloutTrainConfig:
    """What the manifold, sampler and classifier trainers share: Adam (amsgrad) at ``lr``, constant, then a linear decay to
    ``final_lr`` over the last ``1 − decay_start`` of the planned ``steps``; gradient clipping."""

    steps: int = option(20000, "planned updates (sets the LR schedule)", "steps")
    batch_size: int = option(32, "windows per process and update", "positive")
    lr: float = option(1e-3, "peak learning rate", "positive")
    final_lr: float = 1e-5
    decay_start: float = option(0.5, "share of the planned steps at the peak rate before the linear decay", "share",
                                "FRACTION")
    grad_clip: float = 1.0
    checkpoint_every: int = option(0, "updates between checkpoints and validation (0, the default: one epoch)", "steps")
    seed: int = option(0, "random seed")
    bf16: bool = option(False, "bf16 autocast where the device has bf16 matrix units (AMX, AVX-512 BF16, CUDA)")
    ema: float = option(0.0, "average the weights: an exponential moving average with this decay per update (e.g. "
                             "0.995); validation and the model file use it; 0: off", "decay", "DECAY")
