"""rsmt: real-time stylized motion transitions (an implementation of RSMT, Tang et al., SIGGRAPH 2023)."""

__version__ = "0.1.0"  # the package version (pyproject.toml reads it: dynamic = ["version"]); CHANGELOG.md

from rsmt.errors import BvhError, DataError, RsmtError, SkeletonError  # noqa: E402

__all__ = ["BvhError", "DataError", "RsmtError", "Segment", "SkeletonError", "Transition", "__version__"]


def __getattr__(name):  # the engine pulls in torch: import it on first use only
    if name in ("Transition", "Segment"):
        from rsmt.inference import transition

        return getattr(transition, name)
    raise AttributeError(f"module 'rsmt' has no attribute {name!r}")
