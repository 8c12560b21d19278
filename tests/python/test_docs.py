# tests/python/test_docs.py: every public function, class and method has a docstring, and the
# type stubs beside the module name each of them.
import inspect
import pathlib

import arges

PUBLIC = [n for n in dir(arges) if not n.startswith("_")]


def test_everything_has_a_docstring():
    missing = []
    for name in PUBLIC:
        obj = getattr(arges, name)
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if not attr.startswith("_") and not (getattr(member, "__doc__", "") or "").strip():
                    missing.append(f"{name}.{attr}")
    assert not missing
    assert "method" in arges.segment.__doc__ and "min_part_area" in arges.segment.__doc__


def test_the_stubs_are_beside_the_module_and_name_everything():
    stubs = pathlib.Path(arges.__file__).with_name("arges.pyi")
    text = stubs.read_text()
    for name in PUBLIC:
        assert f"def {name}(" in text or f"class {name}" in text or f"{name}:" in text, name
    compile(text, str(stubs), "exec")  # valid Python
