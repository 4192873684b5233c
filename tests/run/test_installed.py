"""The harness as a user gets it from ``pip install``: used from a folder that is not the
checkout, with the shipped scenarios found by name."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The wheel built from the checkout, installed (without dependencies) into a folder."""
    base = tmp_path_factory.mktemp("installed")
    dist, site = base / "dist", base / "site"
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    build = [*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(dist), str(ROOT)]
    subprocess.run(build, check=True, timeout=300)
    (wheel,) = dist.glob("harness-*.whl")
    subprocess.run([*pip, "install", "--no-deps", "--target", str(site), str(wheel)], check=True)
    return site


def harness(site: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = {"PYTHONPATH": str(site), "PATH": "/usr/bin:/bin", "HOME": str(cwd)}
    return subprocess.run(
        [sys.executable, "-m", "harness", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_the_installed_package_runs_shipped_scenarios_by_name(
    installed: Path, tmp_path: Path
) -> None:
    probe = subprocess.run(
        [sys.executable, "-c", "import harness; print(harness.__file__)"],
        cwd=tmp_path,
        env={"PYTHONPATH": str(installed)},
        capture_output=True,
        text=True,
        check=True,
    )
    assert probe.stdout.startswith(str(installed)), probe.stdout  # not the checkout

    listing = harness(installed, tmp_path, "scenarios")
    assert listing.returncode == 0, listing.stderr
    assert "head_on" in listing.stdout and "ch4_s1" in listing.stdout
    assert "_scenarios" in listing.stdout.replace("\n", "")

    code = "from harness.plan.mdp import thesis_3d_problem as p; print(p().goal)"
    problem = subprocess.run(  # the §6.2 problem's data file is in the wheel
        [sys.executable, "-c", code],
        cwd=tmp_path,
        env={"PYTHONPATH": str(installed)},
        capture_output=True,
        text=True,
    )
    assert problem.returncode == 0 and problem.stdout.strip() == "(75, 78, 50)", problem.stderr

    models = harness(installed, tmp_path, "models")
    assert models.returncode == 0, models.stderr
    assert "rcam" in models.stdout and "aerosonde" in models.stdout

    run = harness(installed, tmp_path, "run", "head_on", "--out", "logs/head_on.mcap")
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "logs" / "head_on.mcap").is_file()
    replay = harness(installed, tmp_path, "replay", "logs/head_on.mcap", "--plots", "plots")
    assert replay.returncode == 0, replay.stderr
    assert list((tmp_path / "plots").glob("*.png"))

    regress = harness(installed, tmp_path, "regress", "head_on", "--out", "regress")
    assert regress.returncode == 0, regress.stderr + regress.stdout
    assert "1 passed" in regress.stdout or "passed" in regress.stdout

    docs = harness(installed, tmp_path, "docs")
    assert docs.returncode == 0, docs.stderr
    assert "_docs" in docs.stdout and "log-format.md" in docs.stdout

    unknown = harness(installed, tmp_path, "run", "hed_on")
    assert unknown.returncode == 2
    assert "did you mean head_on" in unknown.stderr and "harness scenarios" in unknown.stderr
