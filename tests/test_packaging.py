"""Packaging: kernels/ and robots/ install inside the tiptop_warp namespace, and pyproject lists every package.

setuptools' package finder cannot see through the package-dir mapping, so pyproject.toml lists the packages
by hand; this test fails when a new package folder is not in that list (it would be missing from a wheel).
"""

import os

import tomllib

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _declared():
    with open(os.path.join(REPO, "pyproject.toml"), "rb") as f:
        return tomllib.load(f)["tool"]["setuptools"]


def _on_disk():
    mapping = _declared()["package-dir"]
    found = set()
    for package, folder in mapping.items():
        root = os.path.join(REPO, folder)
        for dirpath, dirnames, filenames in os.walk(root):
            dirnames[:] = [d for d in dirnames if not d.startswith((".", "__"))]
            if "__init__.py" in filenames:
                rel = os.path.relpath(dirpath, root)
                found.add(package if rel == "." else package + "." + rel.replace(os.sep, "."))
    return found


def test_every_package_folder_is_declared():
    assert _on_disk() == set(_declared()["packages"])


def test_kernels_and_robots_import_under_the_namespace():
    import tiptop_warp.kernels.collision as collision
    import tiptop_warp.robots as robots

    assert os.path.samefile(os.path.dirname(collision.__file__), os.path.join(REPO, "kernels"))
    assert os.path.samefile(os.path.dirname(robots.__file__), os.path.join(REPO, "robots"))
