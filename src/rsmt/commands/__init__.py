"""The commands layer: what `rsmt <command>` runs (the demo, transitions and sequences from files), over the
library; the argument parsing is in :mod:`rsmt.cli`, the studio server in :mod:`rsmt.studio`."""
