"""Moved to :mod:`rsmt.data.runner` (torch-free, so that :mod:`rsmt.runtime` can build on it); kept so that existing
imports work."""

from rsmt.data.runner import (
                              MAX_FRAMES,
                              Pose,
                              Runner,
                              Window,
                              check_style_strength,
                              check_transition,
                              recorded_style_strength,
                              window_frames,
)

__all__ = ["MAX_FRAMES", "Pose", "Runner", "Window", "check_style_strength", "check_transition",
           "recorded_style_strength", "window_frames"]
