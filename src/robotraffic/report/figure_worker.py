"""Draw a command's figures in a forked process that imported matplotlib while the command computed.

Importing matplotlib's Figure machinery costs ≈ 0.35 s on the development machine (mostly
building the property docstrings of every Artist class), about as long as the 5 × 5 grid's
loads take. On a machine with a free core, :func:`overlapped` forks a helper process at the
start of a command; the helper imports :mod:`robotraffic.report.figures` without those
docstrings (:func:`lean_matplotlib`: ≈ 0.1 s less) and loads the fonts by drawing a one-letter
figure, while the command loads the scenario and computes. The report writer then calls
:func:`loads_map` and :func:`validation_scatter` of this module: with a helper they send the
arguments to it (pickled through a pipe). :func:`loads_map` returns at once: the helper draws
while the command writes the rest of its report, and :func:`finish` (called by
``write_report`` before the folder is committed) writes the PNG bytes the helper sent back.
:func:`validation_scatter` waits (it returns the labels it wrote). Without a helper, or if the
helper failed, they draw in this process (within the command's :func:`overlapped` block also
importing matplotlib without its docstrings). Either way the same function draws the same figure
from the same numbers: the PNG is the same bytes (tested).

``loads`` goes further with its load map: once the network is built it sends the scenario and
network (:func:`draft_loads_map`) and the helper draws the part of the map that does not depend on
the loads — the figure, obstacles, sections and markers with stand-in colours, labels, colour bar,
tick artists and text layout (``figures.loads_map_draft`` / ``loads_map_ahead``) — while the
command computes them; as soon as they are known, before the rule comparison, the command sends
only the values (:func:`loads_map_early`, from ``study(on_loads=...)``) and the helper sets the
colours, widths, marker sizes and colour limits, adds the legend, lays the figure out and saves it
(``figures.loads_map_finish``) while the command compares the rules and writes its report, whose
:func:`loads_map` call claims that PNG. A draft changes no pixel: tested against the map made in
one go, and :func:`figures.loads_map` itself is the draft finished at once.

Whether to fork follows the ``run`` command's helper (``robotraffic.study``): two or more cores
and a 1-minute load average of at most cores − 1, or ``ROBOTRAFFIC_OVERLAP=1`` / ``=0`` to force
it either way; only on Linux and from a process without other threads (fork without exec).
The helper ignores Ctrl-C, never writes a file (it sends each PNG back as bytes), is killed
when the command leaves the block (a bad scenario does not wait for its imports or its drawing)
and leaves with ``os._exit``, so it never flushes the command's output buffers or runs its
exit handlers.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import struct
import sys
from collections.abc import Iterator
from typing import Any

__all__ = ["overlapped", "loads_map", "draft_loads_map", "loads_map_early", "validation_scatter", "finish", "wanted", "lean_matplotlib", "font_tables_once"]

_HEADER = struct.Struct("<Q")
_ACTIVE: _Helper | None = None


def wanted() -> bool:
    """Fork a figure helper? ``ROBOTRAFFIC_OVERLAP`` when set, else whether a core is free."""
    import threading

    if not (sys.platform.startswith("linux") and threading.active_count() == 1):
        return False  # fork without exec: Linux, and a process without other threads, only
    from ..overlap import free_core, overlap_setting

    forced = overlap_setting()
    return free_core() if forced is None else forced


def _frame(obj: Any) -> bytes:
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    return _HEADER.pack(len(data)) + data


def _send(fd: int, obj: Any) -> None:
    _send_frame(fd, _frame(obj))


def _send_frame(fd: int, frame: bytes) -> None:
    view = memoryview(frame)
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


def lean_matplotlib() -> bool:
    """Import matplotlib without the docstrings it builds for its Artist classes.

    Used by the helper, and by the command's own process when it draws within :func:`overlapped`.
    Each Artist subclass builds, as it is defined, the signature and docstring of its ``set``
    method (``Artist._update_set_signature_and_docstring``, which lists every property through
    ``ArtistInspector``), and modules fill ``%(Name:kwdoc)s`` in their docstrings with
    :func:`matplotlib.artist.kwdoc`: ≈ 40 % of importing matplotlib's Figure machinery. They are
    documentation only (``help()``, ``inspect.signature``); drawing never reads them. The helper
    is a throwaway process that only saves PNGs, so it imports matplotlib with both skipped
    (``set`` keeps its ``_autogenerated_signature`` flag, which the subclass hook tests). Returns
    whether it did: not when matplotlib's Artists are imported already or its internals differ.
    """
    if "matplotlib.figure" in sys.modules or "matplotlib.lines" in sys.modules:
        return False
    from matplotlib import artist

    if not (hasattr(artist.Artist, "_update_set_signature_and_docstring") and hasattr(artist, "kwdoc")):
        return False

    def no_docstring(cls) -> None:
        cls.set._autogenerated_signature = True

    artist.Artist._update_set_signature_and_docstring = classmethod(no_docstring)
    artist.kwdoc = lambda _artist: ""
    return True


class _FontTables:
    """A font whose SFNT tables are read once (see :func:`font_tables_once`); anything else is the font's."""

    __slots__ = ("font", "tables")

    def __init__(self, font) -> None:
        self.font, self.tables = font, {}

    def get_sfnt_table(self, name: str):
        tables = self.tables
        if name not in tables:
            tables[name] = self.font.get_sfnt_table(name)
        return tables[name]

    def __getattr__(self, name: str):
        return getattr(self.font, name)


def font_tables_once() -> bool:
    """In the helper (and in the command's process within :func:`overlapped`): matplotlib's text
    layout reads the font's OS/2 and head tables anew for every
    layout of every text (``Text._get_layout``: ≈ 530 reads, ≈ 7 % of the 5 × 5 grid's load map);
    they are constant per font file, so here each font's are read once. The same numbers, so the
    same pixels (the helper's PNGs are compared with in-process ones). Returns whether it did."""
    import matplotlib.text as mtext

    get_font = getattr(mtext, "get_font", None)
    if get_font is None or getattr(get_font, "_tables_once", False):
        return False
    proxies: dict[int, _FontTables] = {}

    def get_font_tables_once(*args, **kwargs):
        font = get_font(*args, **kwargs)
        p = proxies.get(id(font))
        if p is None or p.font is not font:
            p = proxies[id(font)] = _FontTables(font)
        return p

    get_font_tables_once._tables_once = True
    mtext.get_font = get_font_tables_once
    return True


def _serve(jobs: int, replies: int) -> None:  # pragma: no cover - runs in the forked helper
    import io
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:  # the warm-up (fonts, PNG writer) comes in the first wait for a job, below
        lean_matplotlib()
        from . import figures

        font_tables_once()
        ready = True
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, which draws itself
        ready = repr(exc)
    import select

    warm = ready is not True
    draft = None  # (scenario, net, the draft or None when drafting failed) of the last loads_map_draft job
    while True:
        if not warm and not select.select([jobs], [], [], 0)[0]:
            # fonts and PNG writer loaded while no job waits; a job waiting goes first (a draft
            # loads what the warm-up would: it then saves the map's draw nothing measurable)
            warm = True
            with contextlib.suppress(Exception):
                figures.warm_up()
        try:
            name, args, kwargs = _recv(jobs)
        except (EOFError, OSError):
            return
        if name == "loads_map_draft":  # no reply: the parent sends loads_map_finish later
            made = None
            if ready is True:
                with contextlib.suppress(Exception):
                    made = figures.loads_map_draft(*args)
                    figures.loads_map_ahead(made)
            draft = (*args, made)
            warm = True
            continue
        if ready is not True:
            _send(replies, ("error", ready))
            continue
        try:
            png = io.BytesIO()  # the PNG goes back to the parent, which writes it into its report folder
            if name == "loads_map_finish":  # args: path, node_xi, section_xi, title, label
                scenario, net, made = draft
                draft = None
                if made is not None:
                    figures.loads_map_finish(made, png, *args[1:], **kwargs)
                    value = "draft"  # (the parent does not read it; the tests do)
                else:  # the draft failed: the whole map
                    value = figures.loads_map(png, scenario, net, *args[1:], **kwargs)
                _send(replies, ("ok", (value, png.getvalue())))
                continue
            value = getattr(figures, name)(png, *args[1:], **kwargs)
            _send(replies, ("ok", (value, png.getvalue())))
        except BaseException as exc:  # noqa: BLE001
            _send(replies, ("error", f"{type(exc).__name__}: {exc}"))


_PIPE_BYTES = 1 << 20
"""Reply pipe capacity asked for (Linux ``F_SETPIPE_SZ``; at most /proc/sys/fs/pipe-max-size): a
PNG fits, so the helper is not held up by a parent that collects the reply later."""


class _Helper:
    def __init__(self) -> None:
        jobs_r, self.jobs = os.pipe()
        self.replies, replies_w = os.pipe()
        self.jobs_capacity = 65536  # Linux's default pipe capacity
        with contextlib.suppress(Exception):
            import fcntl

            fcntl.fcntl(replies_w, getattr(fcntl, "F_SETPIPE_SZ", 1031), _PIPE_BYTES)
            fcntl.fcntl(self.jobs, getattr(fcntl, "F_SETPIPE_SZ", 1031), _PIPE_BYTES)
            self.jobs_capacity = fcntl.fcntl(self.jobs, getattr(fcntl, "F_GETPIPE_SZ", 1032))
        sys.stdout.flush()
        sys.stderr.flush()
        import gc

        # the objects made so far leave the collector's generations (until close): collections in
        # either process would write to every object's header and so copy every shared page
        gc.freeze()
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

    def submit(self, name: str, args: tuple, kwargs: dict, *, fits: bool = False) -> bool:
        """Send a job (the helper works on it while this process goes on); False when it could not.
        ``fits``: only if it fits into the empty job pipe (the helper, still importing matplotlib,
        reads nothing yet: a longer job would hold this process up until it does)."""
        if self.broken:
            return False
        try:
            frame = _frame((name, args, kwargs))
            if fits and len(frame) > self.jobs_capacity:
                return False
            _send_frame(self.jobs, frame)
        except (OSError, pickle.PicklingError):
            self.broken = True
            return False
        return True

    def receive(self) -> tuple[bool, Any]:
        """The reply to the oldest job not yet answered: (True, (result, PNG bytes)), or (False, None)
        when the helper failed (it is then used no more)."""
        if self.broken:
            return False, None
        try:
            status, value = _recv(self.replies)
        except (EOFError, OSError, pickle.UnpicklingError):
            self.broken = True
            return False, None
        if status != "ok":
            self.broken = True
            return False, None
        return True, value

    def close(self) -> None:
        """End the helper at once: it never writes into the report folder (PNGs come back as
        bytes), so a bad scenario or Ctrl-C need not wait for its imports or its drawing."""
        import signal

        for fd in (self.jobs, self.replies):
            with contextlib.suppress(OSError):
                os.close(fd)
        with contextlib.suppress(OSError):
            os.kill(self.pid, signal.SIGKILL)
        with contextlib.suppress(ChildProcessError, OSError):
            os.waitpid(self.pid, 0)
        import gc

        gc.unfreeze()


_PENDING: list[Any] = []
"""Jobs sent to the helper whose PNG is not written yet, oldest first (see :func:`finish`)."""


@contextlib.contextmanager
def overlapped(enabled: bool = True) -> Iterator[bool]:
    """Within the block, :func:`loads_map` and :func:`validation_scatter` draw in a helper forked
    on entry (when ``enabled`` and :func:`wanted`); yields whether there is one. On leaving the
    block normally the figures still pending are finished (:func:`finish`); on an exception they
    are dropped and the helper is killed."""
    global _ACTIVE, _LEAN_HERE, _DRAFTED, _EARLY
    helper = None
    if enabled and _ACTIVE is None and wanted() and "matplotlib.figure" not in sys.modules:
        try:
            helper = _Helper()
        except OSError:
            helper = None
    _ACTIVE = helper
    lean_before = _LEAN_HERE
    _LEAN_HERE = enabled  # a figure drawn in this process within the block imports matplotlib lean
    try:
        yield helper is not None
        finish()
    finally:
        _PENDING.clear()
        _ACTIVE = _DRAFTED = _EARLY = None
        _LEAN_HERE = lean_before
        if helper is not None:
            helper.close()


def finish() -> None:
    """Write the PNG of every figure sent to the helper and not yet written, in the order sent;
    a figure the helper could not draw is drawn here. Call it before the folder that receives
    the figures is committed (``write_report`` does); without a helper there is nothing to do.
    The reply to a :func:`loads_map_early` that no :func:`loads_map` claimed is read and dropped."""
    global _EARLY
    while _PENDING:
        entry = _PENDING.pop(0)
        name, args, kwargs = entry
        if name == "early":  # not claimed: nothing to write
            if _EARLY is not None and _EARLY[0] is entry:
                _EARLY = None
            if _ACTIVE is not None:
                _ACTIVE.receive()
            continue
        done, value = _ACTIVE.receive() if _ACTIVE is not None else (False, None)
        if done:
            from pathlib import Path

            Path(args[0]).write_bytes(value[1])
        else:
            _draw_here(name, args, kwargs)


_LEAN_HERE = False
"""Within :func:`overlapped` (the command line's block), a figure drawn in this process — no free
core, or the helper failed — imports matplotlib as the helper does (:func:`lean_matplotlib`,
:func:`font_tables_once`): the command's process shows no documentation. Outside it (the library's
``write_report``) matplotlib is imported as it is."""


def _draw_here(name: str, args: tuple, kwargs: dict) -> Any:
    if _LEAN_HERE and "matplotlib.text" not in sys.modules:
        lean_matplotlib()
        from . import figures

        font_tables_once()
    from . import figures

    return getattr(figures, name)(*args, **kwargs)


def _draw(name: str, args: tuple, kwargs: dict, *, wait: bool) -> Any:
    """Draw figure ``name`` (first argument: the PNG's path) in the helper when there is one,
    else here. ``wait`` False: only send it (the PNG is written by :func:`finish`; returns None)."""
    if _ACTIVE is not None and _ACTIVE.submit(name, args, kwargs):
        if not wait:
            _PENDING.append((name, args, kwargs))
            return None
        finish()  # the figures sent before this one first: replies come in the order sent
        done, value = _ACTIVE.receive()
        if done:
            from pathlib import Path

            Path(args[0]).write_bytes(value[1])
            return value[0]
    return _draw_here(name, args, kwargs)


_DRAFTED: tuple[Any, Any] | None = None
"""(scenario, network) of the load map the helper is drafting (:func:`draft_loads_map`), until
:func:`loads_map` sends it the values."""


def draft_loads_map(scenario: Any, net: Any) -> None:
    """Let the helper, when there is one, draw the part of the load map of ``scenario`` and ``net``
    that does not depend on the loads (:func:`robotraffic.report.figures.loads_map_draft` and
    :func:`~robotraffic.report.figures.loads_map_ahead`) while this process computes them; the
    next :func:`loads_map` of the same two objects then sends only the values (and the title and
    label). Returns at once; without a helper, or when the pickled scenario and network do not fit
    into the job pipe (1 MiB where Linux allows it; the helper may not be reading yet), it does
    nothing. The PNG is the same bytes (tested)."""
    global _DRAFTED
    if _ACTIVE is not None and not _PENDING and _ACTIVE.submit("loads_map_draft", (scenario, net), {}, fits=True):
        _DRAFTED = (scenario, net)


_EARLY: tuple[Any, ...] | None = None
"""(its entry in :data:`_PENDING`, the arguments without the path, the keyword arguments) of the
load map :func:`loads_map_early` sent, until a :func:`loads_map` with the same arguments claims it."""


def _submit_loads_map(args: tuple, kwargs: dict) -> bool:
    """Send load map ``args`` (path first) to the helper: only the values (and the title and label)
    after a :func:`draft_loads_map` of the same scenario and network, else everything."""
    global _DRAFTED
    drafted, _DRAFTED = _DRAFTED, None
    if drafted is not None and len(args) >= 3 and args[1] is drafted[0] and args[2] is drafted[1]:
        return _ACTIVE.submit("loads_map_finish", (args[0], *args[3:]), kwargs)
    return _ACTIVE.submit("loads_map", args, kwargs)


def _same(a: tuple, b: tuple) -> bool:
    import numpy as np

    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            if not (isinstance(x, np.ndarray) and isinstance(y, np.ndarray) and x.dtype == y.dtype
                    and x.shape == y.shape and x.tobytes() == y.tobytes()):
                return False
        elif x is not y and not (isinstance(x, str) and x == y):
            return False
    return True


def loads_map_early(*args: Any, **kwargs: Any) -> None:
    """Send the helper, when there is one, a load map before the report asks for it:
    :func:`loads_map`'s arguments without the path. The command computes on (``loads``: the rule
    comparison) while the helper draws; the report's :func:`loads_map` with the same arguments
    (the same scenario and network objects, the same values byte for byte, the same title and
    label) then only names the file the PNG goes to. A map sent early and never claimed is
    dropped. Without a helper it does nothing."""
    global _EARLY
    if _ACTIVE is None or _EARLY is not None or not _submit_loads_map((None, *args), kwargs):
        return
    entry = ["early", (), {}]  # loads_map fills it in when it claims the map
    _PENDING.append(entry)
    _EARLY = (entry, args, kwargs)


def loads_map(*args: Any, **kwargs: Any) -> None:
    """:func:`robotraffic.report.figures.loads_map`, in the helper when there is one; it returns
    at once and the PNG is written by :func:`finish` (or on leaving :func:`overlapped`). After a
    :func:`draft_loads_map` of the same scenario and network only the values go to the helper;
    after a :func:`loads_map_early` of the same arguments nothing does (the helper drew it)."""
    global _EARLY
    early = _EARLY
    if early is not None and any(e is early[0] for e in _PENDING):
        entry, early_args, early_kwargs = early
        if _same(tuple(args[1:]), tuple(early_args)) and set(kwargs) == set(early_kwargs) and _same(
                tuple(kwargs[k] for k in sorted(kwargs)), tuple(early_kwargs[k] for k in sorted(kwargs))):
            entry[:] = ["loads_map", args, kwargs]  # drawn here from these if the helper fails
            _EARLY = None
            return
    if _ACTIVE is not None and _submit_loads_map(args, kwargs):
        _PENDING.append(("loads_map", args, kwargs))
        return
    _draw("loads_map", args, kwargs, wait=False)


def validation_scatter(*args: Any, **kwargs: Any) -> list[str]:
    """:func:`robotraffic.report.figures.validation_scatter`, in the helper when there is one
    (waits for it: it returns the labels it wrote)."""
    return _draw("validation_scatter", args, kwargs, wait=True)
