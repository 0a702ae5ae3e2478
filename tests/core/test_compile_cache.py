"""numba's cache must not run old machine code after a change to any of core's files."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from core.compile_cache import CORE, prune_versions, sources_fingerprint

TRIAL = ("import core; from core.trial import run_trial_recorded; "
         "_, actions = run_trial_recorded('mountaincar', 'ac', {}, 3000, 0, 10, record=True); "
         "print(core.__file__); print(repr(actions.sum()))")


def copy_core(target: Path) -> Path:
    shutil.copytree(CORE, target / "core", ignore=shutil.ignore_patterns("__pycache__"))
    return target / "core"


def test_the_fingerprint_follows_every_source(tmp_path):
    copy = copy_core(tmp_path)
    assert sources_fingerprint(copy) == sources_fingerprint(CORE)
    traces = copy / "traces.py"
    traces.write_text(traces.read_text() + "\n")
    edited = sources_fingerprint(copy)
    assert edited != sources_fingerprint(CORE)
    (copy / "envs" / "cartpole.py").rename(copy / "envs" / "cartpole2.py")
    assert sources_fingerprint(copy) not in (edited, sources_fingerprint(CORE))


def test_an_edit_of_an_inlined_callee_alone_is_compiled_afresh(tmp_path):
    """core.agents is unchanged, core.traces (inlined into its loop) changes the result."""
    copy = copy_core(tmp_path / "src")
    env = {**os.environ, "PYTHONPATH": str(tmp_path / "src"), "NUMBA_CACHE_DIR": str(tmp_path / "cache")}

    def trial() -> list[str]:
        out = subprocess.run([sys.executable, "-c", TRIAL], env=env, cwd=tmp_path, check=True,
                             capture_output=True, text=True)
        return out.stdout.split()

    where, before = trial()
    assert Path(where).parent == copy
    traces = copy / "traces.py"
    source = traces.read_text()
    pending = "term = c[i] * g[i] * overlap[i]"
    assert pending in source
    traces.write_text(source.replace(pending, "term = 2.0 * c[i] * g[i] * overlap[i]"))
    assert trial()[1] != before
    traces.write_text(source)
    assert trial()[1] == before


def test_prune_keeps_the_newest_versions(tmp_path):
    for i in range(6):
        folder = tmp_path / f"core-{i}"
        folder.mkdir()
        os.utime(folder, (1_000_000 + i, 1_000_000 + i))
    (tmp_path / "other").mkdir()
    prune_versions(tmp_path, 4)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["core-2", "core-3", "core-4", "core-5", "other"]
