"""Frame counts of the training windows, shared by the data cache, the sampler, the engine, the benchmark and the CLI (docs/design.md §4).

Defined here once, free of torch, so that the command line's help text can name them without importing a model.
"""

CONTEXT_FRAMES = 10  # frames of context before a transition
STYLE_FRAMES = 120  # frames of a style clip (4 s at 30 fps)
