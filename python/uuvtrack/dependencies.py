"""Turn a missing third-party package into one message that says how to install it.

uuvtrack's Python tools use Debian's ``/usr/bin/python3`` with the ``python3-*`` packages;
pip is not used.
"""
import importlib
import sys
from typing import NoReturn

DEBIAN_PACKAGES = {"numpy": "python3-numpy", "matplotlib": "python3-matplotlib",
                   "mpl_toolkits": "python3-matplotlib", "pandas": "python3-pandas",
                   "scipy": "python3-scipy"}


def missing_dependency_message(exc: ImportError) -> str:
    """One line naming the package ``exc`` failed to import and the command that installs it."""
    top = (exc.name or "").split(".")[0]
    package = DEBIAN_PACKAGES.get(top)
    if package is None:
        return f"cannot import {exc.name or 'a module'}: {exc}"
    return (f"{top} is not importable by {sys.executable}: install it with "
            f"`apt-get install {package}` and run Debian's /usr/bin/python3")


def exit_for_missing_dependency(program: str, exc: ImportError) -> NoReturn:
    """Leave the process with status 1 and the install hint on stderr (no traceback)."""
    sys.exit(f"{program}: error: {missing_dependency_message(exc)}")


def optional_import(module: str, purpose: str):
    """``module`` imported, or ImportError saying that ``purpose`` (e.g. "RunResult.to_pandas()")
    needs it and how to install it; uuvtrack works without it otherwise."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise ImportError(f"{purpose} needs {module.split('.')[0]}, an optional dependency: "
                          f"{missing_dependency_message(exc)}", name=exc.name) from exc
