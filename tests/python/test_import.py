# Every module imports in a fresh interpreter from the build tree (PYTHONPATH the modules' directory, as
# kingen_add_kinematics PYTHON builds them), all of them into one process, with the stub beside each.
import os
import subprocess
import sys

from conftest import MODULES, MODULES_DIR


def test_every_module_imports_in_a_fresh_interpreter():
    code = "import importlib\nfor name in {!r}:\n    m = importlib.import_module(name)\n    print(name, m.dof, m.__file__)\n"
    env = dict(os.environ, PYTHONPATH=str(MODULES_DIR))
    out = subprocess.run([sys.executable, "-c", code.format(MODULES)], env=env, capture_output=True, text=True, check=True)
    lines = [line.split(" ", 2) for line in out.stdout.splitlines()]
    assert [name for name, _, _ in lines] == MODULES
    for name, _, path in lines:
        assert os.path.dirname(path) == str(MODULES_DIR) and os.path.basename(path).startswith(name + ".cpython")
        assert (MODULES_DIR / f"{name}.pyi").is_file()


def test_without_the_path_nothing_imports():
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run([sys.executable, "-c", f"import {MODULES[0]}"], env=env, capture_output=True, text=True,
                         cwd="/")
    assert out.returncode != 0 and "ModuleNotFoundError" in out.stderr
