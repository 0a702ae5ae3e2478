"""Where numba keeps core's compiled code: one folder per version of core's sources.

numba notices a change to a cached function only when *its own* file changes (a
documented limitation), but the compiled loop of ``core.agents`` inlines the
functions of every other core module.  With numba's own cache beside the sources,
an edit of ``core/traces.py`` alone -- or an upgrade that changes only it -- would
go on running the old machine code: old results under a new ``RESULTS_VERSION``,
or a crash when the arrays' layout has changed.  A folder named by a hash of all of
core's sources -- and of the environment modules named in ``MLSWEEP_ENVIRONMENTS``,
whose steps the loop inlines too -- is compiled afresh whenever any of them changes.
"""

import hashlib
import importlib.util
import os
import shutil
from pathlib import Path

import numba

CORE = Path(__file__).resolve().parent
KEEP = 4  # folders of earlier versions kept, for processes of those versions still running


def sources_fingerprint(root: Path = CORE) -> str:
    """A hash of every Python source under ``root`` (names and contents)."""
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()[:16]


def plugin_modules() -> list[str]:
    """The environment modules outside core that ``MLSWEEP_ENVIRONMENTS`` names (core.envs imports them)."""
    return [m.strip() for m in os.environ.get("MLSWEEP_ENVIRONMENTS", "").split(",") if m.strip()]


def plugin_sources() -> list[Path]:
    """The files of the modules of ``plugin_modules`` (found, not imported)."""
    found = []
    for name in plugin_modules():
        spec = importlib.util.find_spec(name)
        if spec is not None and spec.origin:
            found.append(Path(spec.origin))
    return found


def cache_base() -> Path:
    """``NUMBA_CACHE_DIR`` if set, else the user's cache folder."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return Path(os.environ["NUMBA_CACHE_DIR"])
    home = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(home) / "mlsweep" / "numba"


def use_versioned_cache() -> Path:
    """Point numba's cache at this version's folder; call before any function is decorated."""
    fingerprint = sources_fingerprint()
    for path in plugin_sources():
        fingerprint = hashlib.sha256((fingerprint + path.read_text()).encode()).hexdigest()[:16]
    folder = cache_base() / f"core-{fingerprint}"
    if not folder.exists():
        prune_versions(folder.parent, KEEP)
    numba.config.CACHE_DIR = str(folder)  # type: ignore[attr-defined]  # numba makes its settings at import
    return folder


def prune_versions(base: Path, keep: int) -> None:
    """Remove all but the ``keep`` most recently written version folders."""
    if not base.is_dir():
        return
    versions = sorted(base.glob("core-*"), key=lambda p: p.stat().st_mtime, reverse=True)
    for old in versions[keep:]:
        shutil.rmtree(old, ignore_errors=True)
