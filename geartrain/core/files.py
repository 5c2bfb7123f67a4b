"""Writing files without losing anything: refuse to overwrite unless told, and write
atomically (a temporary file beside the target, then a rename), so that a failure
never leaves a half-written file where a good one was."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO

from ..errors import GearTrainError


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
    path = Path(path)
    if path.exists() and not overwrite:
        raise error(f"{path}: exists; pass overwrite=True (--force) to replace it")
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as err:
        raise error(f"{path}: cannot write: {err.strerror}") from None
    try:
        # mkstemp makes the file private (0600); a written result gets the usual
        # permissions of a new file under the user's umask
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        with os.fdopen(fd, "w", newline="", encoding="utf-8") as fh:
            write(fh)
        os.replace(tmp, path)
    except OSError as err:
        Path(tmp).unlink(missing_ok=True)
        raise error(f"{path}: cannot write: {err.strerror}") from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text(path: str | Path, text: str, *, overwrite: bool = False, error=GearTrainError):
    """Write ``text`` to ``path`` atomically (see :func:`write_atomic`)."""
    write_atomic(path, lambda fh: fh.write(text), overwrite=overwrite, error=error)
