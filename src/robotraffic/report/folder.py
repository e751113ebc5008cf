"""Report folders written atomically: build in a temporary sibling, then rename into place.

A failed or interrupted run leaves the previous report (or nothing) at the destination,
never a half-written one. Temporary folders left by a killed process (their names carry the
pid) are removed by the next run.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

__all__ = ["atomic_folder", "TMP_PREFIX", "not_replaceable"]

TMP_PREFIX = ".robotraffic-tmp-"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_stale(parent: Path) -> None:
    """Remove temporary folders under ``parent`` whose writing process is gone."""
    if not parent.is_dir():
        return
    for p in parent.iterdir():
        if not p.name.startswith(TMP_PREFIX):
            continue
        try:
            pid = int(p.name[len(TMP_PREFIX) :].split("-")[0])
        except ValueError:
            continue
        if pid != os.getpid() and not _pid_alive(pid):
            shutil.rmtree(p, ignore_errors=True)


REPORT_MARKS = ("manifest.json", "summary.md")
"""Files every report folder has (loads, run, sweep, fleet-size, plan-landmarks): a folder with both is an
earlier report, which a new one replaces as a whole."""


def not_replaceable(dest: str | os.PathLike[str]) -> str | None:
    """Why ``dest`` must not be replaced by a report, or None: it may be missing, empty, or an earlier
    report (it has :data:`REPORT_MARKS`); a folder holding anything else would be deleted with it."""
    dest = Path(dest)
    if not dest.is_dir():
        return None
    names = {p.name for p in dest.iterdir()}
    if not names or all((dest / m).is_file() for m in REPORT_MARKS):
        return None
    shown = ", ".join(sorted(names)[:3]) + (", ..." if len(names) > 3 else "")
    return (f"{dest} holds {len(names)} entr{'y' if len(names) == 1 else 'ies'} ({shown}) and is no earlier report "
            f"(no {' and '.join(REPORT_MARKS)}); a report replaces its folder as a whole, so give a new or empty folder")


@contextlib.contextmanager
def atomic_folder(dest: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary folder; on success it replaces ``dest``, on error it is removed.

    ``dest`` may be missing, empty or an earlier report (:func:`not_replaceable`); any other folder
    raises ``FileExistsError`` before anything is written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp()) / "rep"
    >>> with atomic_folder(d) as tmp:
    ...     _ = (tmp / "a.csv").write_text("x\\n")
    >>> sorted(p.name for p in d.iterdir())
    ['a.csv']
    """
    dest = Path(dest).absolute()
    why = not_replaceable(dest)
    if why:
        raise FileExistsError(why)
    parent = dest.parent
    parent.mkdir(parents=True, exist_ok=True)
    clean_stale(parent)
    tmp = Path(tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{os.getpid()}-", dir=parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes 0700; the report folder follows the umask like its files
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if dest.exists():
        old = Path(tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{os.getpid()}-old-", dir=parent))
        os.rmdir(old)
        os.rename(dest, old)
    try:
        os.rename(tmp, dest)
    except BaseException:
        if old is not None:
            os.rename(old, dest)
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
