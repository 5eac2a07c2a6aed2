"""Write files atomically: a temporary file in the same folder, then ``os.replace``; read and
write an output folder's files without following a symbolic link.

A reader (a browser, the C++ CLI, a person) never sees a half-written figure or report. A
symlink planted in an output folder (``fdo-ntsmc.png -> ../victim``, ``runs.csv ->
/etc/...``) is refused with an OSError naming it, never followed nor replaced, as the C++ side
refuses it: an output folder holds regular files only.
"""
import errno
import os
import stat
import tempfile
from pathlib import Path

FILE_MODE = 0o644


def _refuse(path: Path, what: str):
    raise OSError(errno.ELOOP if what.startswith("a symbolic") else errno.EINVAL,
                  f"{path}: {what}: refusing to follow or replace it (an output folder holds "
                  "regular files only)")


def check_regular_or_missing(path: Path) -> None:
    """OSError unless ``path`` is missing or a regular file (not a symlink, a folder, ...)."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    if stat.S_ISLNK(st.st_mode):
        _refuse(path, "a symbolic link")
    if not stat.S_ISREG(st.st_mode):
        _refuse(path, "not a regular file")


def check_folder(path: Path) -> None:
    """OSError when ``path`` (a folder inside an output folder) is a symlink."""
    if os.path.islink(path):
        _refuse(path, "a symbolic link to a folder")


def open_in_folder(path: Path, mode: str = "r", **kwargs):
    """``open(path, mode)`` for reading a file of an output folder (O_NOFOLLOW: a symlink is
    an OSError, as anything but a regular file is)."""
    if any(c in mode for c in "wax+"):
        raise ValueError(f"open_in_folder: read modes only, not {mode!r}")
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_CLOEXEC)
    except OSError as error:
        if error.errno == errno.ELOOP:
            _refuse(path, "a symbolic link")
        raise
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            _refuse(path, "not a regular file")
        return os.fdopen(fd, mode, **kwargs)
    except BaseException:
        os.close(fd)
        raise


def read_bytes(path: Path) -> bytes:
    """The bytes of a file of an output folder (open_in_folder)."""
    with open_in_folder(path, "rb") as f:
        return f.read()


def read_text(path: Path) -> str:
    """The UTF-8 text of a file of an output folder (open_in_folder)."""
    with open_in_folder(path, "r", encoding="utf-8") as f:
        return f.read()


def write_bytes(path: Path, data: bytes) -> None:
    """Replace ``path`` by a file holding ``data``, all at once; OSError when ``path`` is a
    symlink or not a regular file (it is left as it is)."""
    path = Path(path)
    check_regular_or_missing(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_text(path: Path, text: str) -> None:
    """Replace ``path`` by a UTF-8 file holding ``text``, all at once."""
    write_bytes(path, text.encode("utf-8"))
