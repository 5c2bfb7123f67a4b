"""Writing files without losing anything: refuse to overwrite unless told, and write
atomically (a temporary file beside the target, then a rename), so that a failure
never leaves a half-written file where a good one was."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO

import numpy as np

from geartrain.errors import GearTrainError


def write_atomic(
    path: str | Path,
    write: Callable[[IO[str]], object],
    *,
    overwrite: bool = False,
    error: type[GearTrainError] = GearTrainError,
) -> None:
    """Write ``path`` through ``write(fh)``, atomically.

    Parameters
    ----------
    path : str or Path
    write : callable
        Called with a text file handle (UTF-8, universal newlines off).
    overwrite : bool
        Replace an existing file; otherwise an existing file is an error.
    error : type
        The :class:`GearTrainError` subclass raised.

    Raises
    ------
    GearTrainError
        If ``path`` exists and ``overwrite`` is false, or it cannot be written.
    """

    def produce(tmp: Path) -> None:
        with open(tmp, "w", newline="", encoding="utf-8") as fh:
            write(fh)

    replace_atomic(path, produce, overwrite=overwrite, error=error)


def replace_atomic(
    path: str | Path,
    produce: Callable[[Path], object],
    *,
    overwrite: bool = False,
    error: type[GearTrainError] = GearTrainError,
) -> None:
    """Make ``path`` by ``produce(temporary_path)`` (a binary writer, e.g. a figure's
    ``savefig``), then rename it into place; the same rules as :func:`write_atomic`.

    The temporary file keeps ``path``'s suffix, so writers that choose a format by
    suffix choose the right one.
    """
    path = check_target(path, overwrite=overwrite, error=error)
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=path.suffix)
        os.close(fd)
    except OSError as err:
        raise error(f"{path}: cannot write: {err.strerror}") from None
    try:
        _umask_permissions(tmp)
        produce(Path(tmp))
        os.replace(tmp, path)
    except OSError as err:
        Path(tmp).unlink(missing_ok=True)
        raise error(f"{path}: cannot write: {err.strerror}") from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def check_target(path: str | Path, *, overwrite: bool = False, error=GearTrainError) -> Path:
    """Refuse, before any work, a target that exists (unless ``overwrite``), whose
    folder does not exist, or that is a folder; a path that is not a string or
    :class:`os.PathLike`, or an ``overwrite`` that is not a bool."""
    if not isinstance(path, (str, os.PathLike)) or (isinstance(path, str) and not path):
        raise error(f"the path to write must be a file name (str or Path), got {path!r}")
    if not isinstance(overwrite, (bool, np.bool_)):
        raise error(f"{path}: overwrite must be True or False, got {overwrite!r}")
    path = Path(path)
    if path.is_dir():
        raise error(f"{path}: is a directory, not a file")
    if path.exists() and not overwrite:
        raise error(f"{path}: exists; pass overwrite=True (--force) to replace it")
    if not path.parent.is_dir():
        raise error(f"{path}: its folder {path.parent} does not exist")
    return path


def _umask_permissions(tmp) -> None:
    # mkstemp makes the file private (0600); a written result gets the usual
    # permissions of a new file under the user's umask
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)


def write_text(path: str | Path, text: str, *, overwrite: bool = False, error=GearTrainError):
    """Write ``text`` to ``path`` atomically (see :func:`write_atomic`)."""
    write_atomic(path, lambda fh: fh.write(text), overwrite=overwrite, error=error)
