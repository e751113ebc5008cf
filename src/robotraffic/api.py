"""What ``robotraffic run`` computes, as a Python API: :func:`study` → :class:`Study`, :func:`write_report`,
:func:`critical_points` (re-exported by the package, imported on first use).

A thin façade: the pipeline itself is :mod:`robotraffic.study` (compute once, render after)."""

from __future__ import annotations

from .study import Study, critical_points, study, write_report

__all__ = ["Study", "study", "critical_points", "write_report"]
