"""Moved to :mod:`rsmt.data.foreign` (torch-free, so that :mod:`rsmt.runtime` can build on it); kept so that existing
imports work."""

from rsmt.data.foreign import Foreign, between_model, load_clip_for, model_reference, model_roles, to_model

__all__ = ["Foreign", "between_model", "load_clip_for", "model_reference", "model_roles", "to_model"]
