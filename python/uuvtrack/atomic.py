"""Write files atomically: a temporary file in the same folder, then ``os.replace``.

A reader (a browser, the C++ CLI, a person) never sees a half-written figure or report.
"""
import os
import tempfile
from pathlib import Path

FILE_MODE = 0o644


def write_bytes(path: Path, data: bytes) -> None:
    """Replace ``path`` by a file holding ``data``, all at once."""
    path = Path(path)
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
