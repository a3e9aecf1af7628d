"""The type hints (core.pyi) of tb3_fsr.core and tb3_sim2d.core name every public function, class and attribute
the built modules have (issue 17)."""
import ast
import importlib
import os

import pytest

SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
BUILTIN = {"args", "with_traceback", "add_note"}  # what every exception has


def stub_names(path):
    names = {}
    for node in ast.parse(open(path).read()).body:
        if isinstance(node, ast.ClassDef):
            names[node.name] = {getattr(b, "name", None) or getattr(getattr(b, "target", None), "id", None)
                                for b in node.body}
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = set()
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = set()
    return names


@pytest.mark.parametrize("module, stub", [("tb3_fsr.core", "tb3_fsr/src/tb3_fsr/core.pyi"),
                                          ("tb3_sim2d.core", "tb3_sim2d/src/tb3_sim2d/core.pyi")])
def test_the_stub_names_everything_public(module, stub):
    mod = importlib.import_module(module)
    names = stub_names(os.path.join(SRC, stub))
    missing = []
    for name in (n for n in dir(mod) if not n.startswith("_")):
        if name not in names:
            missing.append(name)
            continue
        obj = getattr(mod, name)
        if isinstance(obj, type):
            missing += ["%s.%s" % (name, a) for a in dir(obj)
                        if not a.startswith("_") and a not in BUILTIN and a not in names[name]]
    assert not missing
    assert all(not n.startswith("_") for n in names)
    assert set(names) <= set(dir(mod))  # nothing stubbed that the module lacks
