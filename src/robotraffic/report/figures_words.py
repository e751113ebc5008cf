"""Words the captions use for the figures' colours (kept apart so tables need not import matplotlib)."""

LOADS_CMAP = "viridis"
"""Colour map of the load and occupancy maps: dark purple (low) through green to yellow (high)."""
COLOUR_SCALE_WORDS = "from dark purple (idle) to yellow (busiest)"
"""How captions describe :data:`LOADS_CMAP`; keep the two in step."""
