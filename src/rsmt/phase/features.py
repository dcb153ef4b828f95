"""Moved to :mod:`rsmt.data.phase_features` (torch-free, so that :mod:`rsmt.runtime` can build on it); kept so that
existing imports work."""

from rsmt.data.phase_features import root_local_velocities, window_starts, windows

__all__ = ["root_local_velocities", "window_starts", "windows"]
