"""The report's templates (gtm_adaptive/reproduce/templates) ship in the wheel, and Jinja2,
which renders them, is one of its dependencies."""

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
TEMPLATES = REPO / "src" / "gtm_adaptive" / "reproduce" / "templates"


@pytest.mark.slow
def test_the_wheel_carries_every_template_and_requires_jinja2(tmp_path):
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(tmp_path), str(REPO)], check=True)
    (whl,) = tmp_path.glob("gtm_adaptive-*.whl")
    with zipfile.ZipFile(whl) as z:
        names = set(z.namelist())
        (meta,) = [n for n in names if n.endswith(".dist-info/METADATA")]
        requires = [line for line in z.read(meta).decode().splitlines()
                    if line.startswith("Requires-Dist: jinja2")]
    used = {m for path in (REPO / "src" / "gtm_adaptive").rglob("*.py")
            for m in re.findall(r'render\("([^"]+)"', path.read_text(encoding="utf-8"))}
    assert used, "no module renders a template"
    for name in used | {p.name for p in TEMPLATES.glob("*.md")}:
        assert (TEMPLATES / name).is_file(), name
        assert f"gtm_adaptive/reproduce/templates/{name}" in names, name
    assert requires, "jinja2 is not a dependency of the wheel"
