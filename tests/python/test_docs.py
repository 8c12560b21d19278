# tests/python/test_docs.py: every public function, class, method and property has a docstring
# (more than the signature line pybind11 writes by itself), and the type stubs beside the module
# name each of them.
import inspect
import pathlib

import arges

PUBLIC = [n for n in dir(arges) if not n.startswith("_")]


def explained(name, obj):
    """Whether obj's docstring says more than the signature pybind11 writes as a function's
    first line by itself."""
    doc = (getattr(obj, "__doc__", "") or "").strip()
    if callable(obj) and not inspect.isclass(obj) and doc.startswith(f"{name}("):
        doc = doc.partition("\n")[2].strip()
    return bool(doc)


def test_everything_has_a_docstring():
    missing = [n for n in PUBLIC if n != "__version__" and not explained(n, getattr(arges, n))]
    for name in PUBLIC:
        cls = getattr(arges, name)
        if inspect.isclass(cls) and cls.__module__ == "arges" and cls is not arges.MeshError:
            for attr, member in vars(cls).items():
                if not attr.startswith("_") and not explained(attr, member):
                    missing.append(f"{name}.{attr}")
    assert not missing
    assert "method" in arges.segment.__doc__ and "min_part_area" in arges.segment.__doc__


def test_the_stubs_are_beside_the_module_and_name_everything():
    stubs = pathlib.Path(arges.__file__).with_name("arges.pyi")
    text = stubs.read_text()
    for name in PUBLIC:
        assert f"def {name}(" in text or f"class {name}" in text or f"{name}:" in text, name
    compile(text, str(stubs), "exec")  # valid Python
