"""Whether to run work beside the main process: the ``ROBOTRAFFIC_OVERLAP`` setting and a free core.

Used by :mod:`robotraffic.study` (analytic stages beside the simulation) and
:mod:`robotraffic.report.figure_worker` (the figure helper of ``loads``). Imports only the
standard library, so it costs nothing at start-up.
"""

from __future__ import annotations

import os

__all__ = ["overlap_setting", "free_core"]


def overlap_setting() -> bool | None:
    """``ROBOTRAFFIC_OVERLAP``: True or False when set (``0``, empty, ``no``, ``false``: False), None when not."""
    env = os.environ.get("ROBOTRAFFIC_OVERLAP")
    if env is None:
        return None
    return env not in ("0", "", "no", "false")


def free_core() -> bool:
    """A core to spare: two or more, and the 1-minute load average leaves one idle (where it is known)."""
    cores = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):
        load = 0.0
    return cores >= 2 and load <= cores - 1
