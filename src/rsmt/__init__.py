"""rsmt: real-time stylized motion transitions (an implementation of RSMT, Tang et al., SIGGRAPH 2023)."""

__version__ = "0.1.0"

from rsmt.errors import BvhError, DataError, RsmtError, SkeletonError  # noqa: E402

__all__ = ["BvhError", "DataError", "RsmtError", "SkeletonError", "__version__"]
