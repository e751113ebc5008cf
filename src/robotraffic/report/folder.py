"""Report folders written atomically: build in a temporary sibling, then rename into place.

A failed or interrupted run leaves the previous report (or nothing) at the destination,
never a half-written one. Temporary folders left by a killed process (their names carry the
pid) are removed by the next run.
"""

from __future__ import annotations

import contextlib
import json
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


def _written(dest: Path) -> list[str] | None:
    """The files an earlier report says it wrote (``manifest.json``'s ``files``, relative paths), [] for a
    report of before that list (its manifest is robotraffic's: it names the scenario or the command), None when
    ``dest`` is no report."""
    if not all((dest / m).is_file() for m in REPORT_MARKS):
        return None
    try:
        man = json.loads((dest / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(man, dict) or not ({"scenario", "command"} & set(man)):
        return None
    files = man.get("files")
    return [str(f) for f in files] if isinstance(files, list) else []


def report_of(path: str | os.PathLike[str]) -> Path | None:
    """The report folder ``path`` is a file of (its folder's manifest.json lists it, or — a report of before that
    list — the folder is a report at all), else None: writing over it would make the report lie."""
    p = Path(path).absolute()
    written = _written(p.parent)
    if written is None:
        return None
    return p.parent if (not written or p.name in written) else None


def not_replaceable(dest: str | os.PathLike[str]) -> str | None:
    """Why ``dest`` must not be replaced by a report, or None: it may be missing, empty, or an earlier
    report (:data:`REPORT_MARKS`, a manifest of robotraffic's) holding only what it wrote (its manifest's
    ``files``; a report of before that list is taken whole); a folder holding anything else would be deleted
    with it, and is refused, naming what is not the report's."""
    dest = Path(dest)
    if not dest.is_dir():
        return None
    names = {p.name for p in dest.iterdir()}
    if not names:
        return None
    written = _written(dest)
    if written is None:
        shown = ", ".join(sorted(names)[:3]) + (", ..." if len(names) > 3 else "")
        return (f"{dest} holds {len(names)} entr{'y' if len(names) == 1 else 'ies'} ({shown}) and is no earlier report "
                f"(no {' and '.join(REPORT_MARKS)} of robotraffic's); a report replaces its folder as a whole, so give "
                "a new or empty folder")
    if not written:
        return None
    mine = set(written) | {"manifest.json"}
    # hidden files (.DS_Store, editor and notebook droppings) go with the folder as before; anything else is the user's
    foreign = sorted(str(p.relative_to(dest)) for p in dest.rglob("*") if p.is_file() and str(p.relative_to(dest))
                     not in mine and not any(part.startswith(".") for part in p.relative_to(dest).parts))
    if not foreign:
        return None
    shown = ", ".join(foreign[:3]) + (", ..." if len(foreign) > 3 else "")
    return (f"{dest} is an earlier report, but it also holds {len(foreign)} file{'s' if len(foreign) > 1 else ''} "
            f"robotraffic did not write ({shown}); a report replaces its folder as a whole, so move "
            f"{'them' if len(foreign) > 1 else 'it'} out or give another folder")


def _list_files(tmp: Path) -> None:
    """Record in ``tmp/manifest.json`` (when there is one) the files of the report, as relative paths."""
    man_path = tmp / "manifest.json"
    if not man_path.is_file():
        return
    try:
        man = json.loads(man_path.read_text(encoding="utf-8"))
    except ValueError:
        return
    if not isinstance(man, dict):
        return
    man["files"] = sorted(str(p.relative_to(tmp)) for p in tmp.rglob("*") if p.is_file() and p.name != "manifest.json")
    man_path.write_text(json.dumps(man, indent=2) + "\n", encoding="utf-8")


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
        _list_files(tmp)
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
