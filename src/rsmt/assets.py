"""The files shipped with the package: the bundled model folders and the sample clips. Torch-free (paths only), so
that the clip loaders, the studio and the command-line parsers can name them without importing a model."""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def bundled(name: str) -> Path:
    """The folder ``rsmt/assets/<name>`` shipped with the package: a bundled model (``"sampler"``, ``"phase"``,
    ``"style-classifier"``, ``"style-judge"``, ...; it may hold no weights in a checkout without the assets) or the
    sample clips (``"samples"``)."""
    return Path(str(resources.files("rsmt").joinpath("assets", name)))


def samples_dir() -> Path:
    """The bundled sample clips (Bandai-Namco dataset 2 walks, one per style)."""
    return bundled("samples")


def sample_clip(style: str) -> Path:
    """The bundled sample walk of ``style``."""
    return next(samples_dir().glob(f"dataset-2_walk_{style}_*.bvh"))
