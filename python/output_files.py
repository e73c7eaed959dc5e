"""Where a tool writes: asked before anything is read or run (unwritable), and each file
written whole or not at all (staged): a full disk or a failed write leaves the file that was
there, never a cut one.
"""

from contextlib import contextmanager
import os
from pathlib import Path
import tempfile


def unwritable(path, writable=None):
    """Why no file can be written at `path`, in words, or None: a folder in its way, a file where
    one of its folders must be, or a folder it cannot write in. A folder that does not exist yet
    is no reason (the writer makes it): the nearest one above that exists is asked. Creates
    nothing that stays. writable: a set of folders found writable already (by calls before),
    not asked again and added to, for a caller with many outputs in few folders."""
    path = Path(path)
    if path.is_dir():
        return "a folder is in the way of the file"
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        if folder.is_symlink():
            return f"{folder} is a broken link"
        folder = folder.parent
    if writable is not None and folder in writable:
        return None
    if not folder.is_dir():
        return f"{folder} is a file, not a folder"
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:
        return f"cannot write in {folder} ({error.strerror or error})"
    if writable is not None:
        writable.add(folder)
    return None


@contextmanager
def staged(path):
    """A temporary name beside `path` (its folders made) to write the file to; renamed onto `path`
    when the block ends, removed if it fails. An OSError names `path`, not the temporary name.
    The temporary name keeps the suffix (a writer that goes by it, such as savefig, still can)."""
    path = Path(path)
    temporary = path.with_name(f".{path.stem}.{os.getpid()}.partial{path.suffix}")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        yield temporary
        temporary.replace(path)
    except OSError as error:
        raise OSError(error.errno, error.strerror or str(error), str(path)) from None
    finally:
        temporary.unlink(missing_ok=True)
