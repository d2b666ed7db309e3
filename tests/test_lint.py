"""Repository hygiene: the code passes ruff with the pyproject.toml config, and CI runs the README's commands.

.ci/run claims to run the README's two quick-start commands verbatim: a README edit that CI does not follow
(or the reverse) fails here.
"""

import os
import re
import shutil
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _ruff():
    exe = os.path.join(os.path.dirname(sys.executable), "ruff")
    return exe if os.path.exists(exe) else shutil.which("ruff")


@pytest.mark.skipif(_ruff() is None, reason="ruff is not installed (pip install -e '.[test]')")
def test_ruff_check_passes():
    out = subprocess.run([_ruff(), "check", "--no-cache", "--output-format", "concise", "."], cwd=REPO,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-1000:]


def test_ci_runs_the_readme_quick_start_verbatim():
    with open(os.path.join(REPO, "README.md")) as f:
        readme = f.read()
    block = re.search(r"## Quick start.*?```bash\n(.*?)```", readme, re.S).group(1)
    commands = [line for line in block.splitlines() if line.strip()]
    with open(os.path.join(REPO, ".ci", "run")) as f:
        ci = [line for line in f.read().splitlines() if line.startswith("python3 ")]
    assert len(commands) == 2 and ci == commands
    assert "ruff check ." in commands[1]  # lint runs after the install and before the tests
    assert commands[1].index("ruff check") < commands[1].index("pytest")


def test_docs_links_stay_inside_the_repository():
    """README and docs/ link files that exist in the repository, and nothing outside it (no ../ paths)."""
    pages = ["README.md"] + [os.path.join("docs", f) for f in os.listdir(os.path.join(REPO, "docs"))
                             if f.endswith(".md")]
    assert "docs/architecture.md" in pages
    for page in pages:
        with open(os.path.join(REPO, page)) as f:
            text = f.read()
        assert "../shared" not in text and "DESIGN.md" not in text, page
        for target in re.findall(r"\]\(([^)#]+)\)", text):
            if "://" in target:
                continue
            path = os.path.normpath(os.path.join(REPO, os.path.dirname(page), target))
            assert path.startswith(REPO + os.sep) and os.path.exists(path), f"{page} -> {target}"
    with open(os.path.join(REPO, "README.md")) as f:
        assert "(docs/architecture.md)" in f.read()


def test_architecture_names_modules_that_exist():
    """Every repository path that docs/architecture.md names in backticks exists (the page follows the code)."""
    with open(os.path.join(REPO, "docs", "architecture.md")) as f:
        text = f.read()
    named = set(re.findall(r"`((?:tiptop_warp|kernels|robots|planning|benchmarks|tests|scenarios)/[\w/.]+)`", text))
    assert len(named) > 10
    for path in sorted(p for p in named if "NAME" not in p):  # NAME: a placeholder
        candidates = [path, os.path.join("tiptop_warp", path)]  # "planning/..." is short for tiptop_warp/planning
        assert any(os.path.exists(os.path.join(REPO, c.rstrip("/"))) for c in candidates), path
