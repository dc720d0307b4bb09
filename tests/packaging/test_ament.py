"""The tree builds with colcon as a ROS user would, and `ros2 run` would find the executor.

ros2cli is not installable here, so the test reproduces its lookup:
``ros2 run PKG EXE`` runs ``<prefix>/lib/PKG/EXE`` for the prefix that the
ament index registers for PKG.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def install_base(tmp_path_factory: pytest.TempPathFactory) -> Path:
    colcon = Path(sys.executable).with_name("colcon")
    if not colcon.exists():
        pytest.skip("colcon is not installed (dev extra)")
    work = tmp_path_factory.mktemp("colcon")
    # Build from a copy so the checkout gets no build/ or install/ folders.
    src = work / "src"
    shutil.copytree(
        ROOT,
        src,
        ignore=shutil.ignore_patterns(".venv", ".git", "build", "install", "log", "traces", "*.rrd", "__pycache__", ".*_cache"),
    )
    run = subprocess.run(
        [str(colcon), "--log-base", str(work / "log"), "build", "--base-paths", str(src),
         "--packages-select", "gpsr_smach",
         "--build-base", str(work / "build"), "--install-base", str(work / "install")],
        capture_output=True, text=True, timeout=300, cwd=work,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    return work / "install"


def test_ament_index_finds_the_executor(install_base: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from ament_index_python.packages import get_package_prefix, get_package_share_directory

    monkeypatch.setenv("AMENT_PREFIX_PATH", f"{install_base / 'gpsr_smach'}{os.pathsep}{os.environ.get('AMENT_PREFIX_PATH', '')}")
    prefix = Path(get_package_prefix("gpsr_smach"))
    assert prefix == install_base / "gpsr_smach"
    for exe in ("executor", "simulator"):
        path = prefix / "lib" / "gpsr_smach" / exe
        assert path.is_file() and os.access(path, os.X_OK), path
        # setuptools writes an entry-point launcher naming the console script
        assert f"'console_scripts', '{exe}'" in path.read_text()
    share = Path(get_package_share_directory("gpsr_smach"))
    assert (share / "package.xml").is_file()
