"""The wheel installs and works: built from this checkout, installed in a throwaway venv, run from elsewhere.

The venv reuses the dependencies of the interpreter running the tests (a ``.pth`` line adds its
site-packages after the venv's own, so the wheel's ``rgtools`` wins over an editable checkout), and every
command runs with the working directory outside the repository, as a user's would.
"""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def wheel_venv(tmp_path_factory) -> tuple[Path, Path]:
    base = tmp_path_factory.mktemp("wheel")
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                            "-w", str(base / "dist"), str(REPO)], capture_output=True, text=True, cwd=base)
    assert build.returncode == 0, build.stderr[-2000:]
    (wheel,) = (base / "dist").glob("rgtools-*.whl")
    venv = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    site = Path(subprocess.run([str(venv / "bin" / "python"), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               capture_output=True, text=True, check=True).stdout.strip())
    (site / "_rgtools_test_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    install = subprocess.run([sys.executable, "-m", "pip", "--python", str(venv / "bin" / "python"), "install",
                              "--no-deps", "-q", str(wheel)], capture_output=True, text=True, cwd=base)
    assert install.returncode == 0, install.stderr[-2000:]
    return wheel, venv


def _run(venv: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return subprocess.run([str(venv / "bin" / "rgtools"), "-q", *args], capture_output=True, text=True, cwd=cwd,
                          env=env, timeout=600)


def test_wheel_holds_only_rgtools_and_its_data(wheel_venv):
    wheel, _ = wheel_venv
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith(".dist-info")}
    assert tops == {"rgtools"}, f"generic top-level names in the wheel: {tops - {'rgtools'}}"
    for data in ("rgtools/manifests/synthetic/catalog.json", "rgtools/manifests/graspnet/instructions.jsonl",
                 "rgtools/prompts/generation/instructions.v1.yaml", "rgtools/annotator/app.py"):
        assert data in names, f"{data} missing from the wheel"


def test_installed_wheel_runs_a_pipeline_from_elsewhere(wheel_venv, tmp_path):
    _, venv = wheel_venv
    where = subprocess.run([str(venv / "bin" / "python"), "-c", "import rgtools, rgtools.annotator.session as s; "
                            "print(rgtools.__file__); print(s.__file__)"], capture_output=True, text=True,
                           cwd=tmp_path, check=True).stdout.split()
    assert all(str(venv) in p for p in where), f"rgtools imported from outside the venv: {where}"
    root = tmp_path / "root"
    steps = [
        ("synth", "--out", str(root), "--scenes", "1", "--frames", "1", "--object-ids", "0,16",
         "--grasp-points", "4", "--min-objects", "2", "--max-objects", "2"),
        ("check", "--root", str(root)),
        ("parts", "import-gt", "--root", str(root)),
        ("assign", "--root", str(root)),
        ("project", "--root", str(root)),
        ("export", "--root", str(root), "--out", str(tmp_path / "shards"), "--executor", "serial",
         "--test-scenes", "0", "--split", "test"),
        ("instructions", "validate", "--bundled", "synthetic"),
        ("instructions", "validate", "--bundled", "graspnet"),
    ]
    for step in steps:
        result = _run(venv, tmp_path, *step)
        assert result.returncode == 0, f"rgtools {' '.join(step)}:\n{result.stdout[-1500:]}\n{result.stderr[-1500:]}"
    assert (tmp_path / "shards" / "manifest.json").is_file()
