"""Draw a command's figures in a forked process that imported matplotlib while the command computed.

Importing matplotlib's Figure machinery costs ≈ 0.35 s on the development machine (mostly
building the property docstrings of every Artist class), about as long as the 5 × 5 grid's
loads take. On a machine with a free core, :func:`overlapped` forks a helper process at the
start of a command; the helper imports :mod:`robotraffic.report.figures` (and loads the fonts
by drawing a one-letter figure) while the command loads the scenario and computes. The report
writer then calls :func:`loads_map` and :func:`validation_scatter` of this module: with a
helper they send the arguments to it (pickled through a pipe) and wait for the PNG; without
one, or if the helper failed, they draw in this process. Either way the same function draws
the same figure from the same numbers: the PNG is the same bytes (tested).

Whether to fork follows the ``run`` command's helper (``robotraffic.study``): two or more cores
and a 1-minute load average of at most cores − 1, or ``ROBOTRAFFIC_OVERLAP=1`` / ``=0`` to force
it either way; only on Linux and from a process without other threads (fork without exec).
The helper ignores Ctrl-C, is killed when the command leaves the block (a bad scenario does not
wait for its imports; between two calls it has nothing half written) and leaves with
``os._exit``, so it never flushes the command's output buffers or runs its exit handlers.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import struct
import sys
from collections.abc import Iterator
from typing import Any

__all__ = ["overlapped", "loads_map", "validation_scatter", "wanted"]

_HEADER = struct.Struct("<Q")
_ACTIVE: _Helper | None = None


def wanted() -> bool:
    """Fork a figure helper? ``ROBOTRAFFIC_OVERLAP`` when set, else whether a core is free."""
    import threading

    if not (sys.platform.startswith("linux") and threading.active_count() == 1):
        return False  # fork without exec: Linux, and a process without other threads, only
    env = os.environ.get("ROBOTRAFFIC_OVERLAP")
    if env is not None:
        return env not in ("0", "", "no", "false")
    cores = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):
        load = 0.0
    return cores >= 2 and load <= cores - 1


def _send(fd: int, obj: Any) -> None:
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    view = memoryview(_HEADER.pack(len(data)) + data)
    while view:
        view = view[os.write(fd, view):]


def _recv(fd: int) -> Any:
    def exactly(n: int) -> bytes:
        parts, got = [], 0
        while got < n:
            chunk = os.read(fd, n - got)
            if not chunk:
                raise EOFError("the figure helper closed its pipe")
            parts.append(chunk)
            got += len(chunk)
        return b"".join(parts)

    (n,) = _HEADER.unpack(exactly(_HEADER.size))
    return pickle.loads(exactly(n))


def _serve(jobs: int, replies: int) -> None:  # pragma: no cover - runs in the forked helper
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
        from . import figures

        figures.warm_up()
        ready = True
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, which draws itself
        ready = repr(exc)
    while True:
        try:
            name, args, kwargs = _recv(jobs)
        except (EOFError, OSError):
            return
        if ready is not True:
            _send(replies, ("error", ready))
            continue
        try:
            _send(replies, ("ok", getattr(figures, name)(*args, **kwargs)))
        except BaseException as exc:  # noqa: BLE001
            _send(replies, ("error", f"{type(exc).__name__}: {exc}"))


class _Helper:
    def __init__(self) -> None:
        jobs_r, self.jobs = os.pipe()
        self.replies, replies_w = os.pipe()
        sys.stdout.flush()
        sys.stderr.flush()
        self.pid = os.fork()
        if self.pid == 0:  # pragma: no cover - the helper
            code = 0
            try:
                os.close(self.jobs)
                os.close(self.replies)
                _serve(jobs_r, replies_w)
            except BaseException:  # noqa: BLE001
                code = 1
            finally:
                os._exit(code)
        os.close(jobs_r)
        os.close(replies_w)
        self.broken = False

    def call(self, name: str, args: tuple, kwargs: dict) -> tuple[bool, Any]:
        """(True, result) when the helper drew the figure, (False, None) when it could not."""
        if self.broken:
            return False, None
        try:
            _send(self.jobs, (name, args, kwargs))
            status, value = _recv(self.replies)
        except (EOFError, OSError, pickle.PicklingError):
            self.broken = True
            return False, None
        if status != "ok":
            self.broken = True
            return False, None
        return True, value

    def close(self) -> None:
        """End the helper at once: between calls it holds nothing half written (a call returns
        only after its PNG is complete), so a bad scenario or Ctrl-C need not wait for its imports."""
        import signal

        for fd in (self.jobs, self.replies):
            with contextlib.suppress(OSError):
                os.close(fd)
        with contextlib.suppress(OSError):
            os.kill(self.pid, signal.SIGKILL)
        with contextlib.suppress(ChildProcessError, OSError):
            os.waitpid(self.pid, 0)


@contextlib.contextmanager
def overlapped(enabled: bool = True) -> Iterator[bool]:
    """Within the block, :func:`loads_map` and :func:`validation_scatter` draw in a helper forked
    on entry (when ``enabled`` and :func:`wanted`); yields whether there is one."""
    global _ACTIVE
    helper = None
    if enabled and _ACTIVE is None and wanted() and "matplotlib.figure" not in sys.modules:
        try:
            helper = _Helper()
        except OSError:
            helper = None
    _ACTIVE = helper
    try:
        yield helper is not None
    finally:
        _ACTIVE = None
        if helper is not None:
            helper.close()


def _draw(name: str, *args: Any, **kwargs: Any) -> Any:
    if _ACTIVE is not None:
        done, value = _ACTIVE.call(name, args, kwargs)
        if done:
            return value
    from . import figures

    return getattr(figures, name)(*args, **kwargs)


def loads_map(*args: Any, **kwargs: Any) -> None:
    """:func:`robotraffic.report.figures.loads_map`, in the helper when there is one."""
    return _draw("loads_map", *args, **kwargs)


def validation_scatter(*args: Any, **kwargs: Any) -> list[str]:
    """:func:`robotraffic.report.figures.validation_scatter`, in the helper when there is one."""
    return _draw("validation_scatter", *args, **kwargs)
