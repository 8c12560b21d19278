# tests/python/test_docs.py: every public function, class, method and property has a docstring
# (more than the signature line pybind11 writes by itself), and the type stubs beside the module
# name each of them.
import ast
import inspect
import pathlib
import re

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
    assert "method" in arges.segment.__doc__ and "min_area_fraction" in arges.segment.__doc__


def test_the_stubs_are_beside_the_module_and_name_everything():
    stubs = pathlib.Path(arges.__file__).with_name("arges.pyi")
    text = stubs.read_text()
    for name in PUBLIC:
        assert f"def {name}(" in text or f"class {name}" in text or f"{name}:" in text, name
    compile(text, str(stubs), "exec")  # valid Python


def declared_options(doc):
    """The option names a docstring lists from the declarations: lines "  key (kind...": ..."."""
    return re.findall(r"^  (\w+) \(", doc, re.M)


def test_the_stubs_name_the_declared_repair_options():
    stubs = pathlib.Path(arges.__file__).with_name("arges.pyi")
    tree = ast.parse(stubs.read_text())
    read_mesh = next(f for f in tree.body if isinstance(f, ast.FunctionDef) and f.name == "read_mesh")
    assert [a.arg for a in read_mesh.args.kwonlyargs] == declared_options(arges.read_mesh.__doc__)


def test_the_docstrings_list_every_method_s_options_with_their_types():
    doc = arges.segment.__doc__
    for name in ["base_vertices", "linkage", "r_max", "persistence", "smoothing_lambda",
                 "min_area_fraction"]:
        assert name in declared_options(doc), name
    assert re.search(r"^  linkage \(transitive\|representative; default transitive\): ", doc, re.M)
    assert re.search(r"^  base_vertices \(an integer; \[1, 1024\]; default 64\): ", doc, re.M)
    assert "kept" in declared_options(arges.arg.__doc__)


def test_the_tutorial_runs(tmp_path, monkeypatch, capsys):
    """docs/python.md's tutorial: its python blocks, in order, in one namespace, in an empty
    folder."""
    page = pathlib.Path(__file__).parents[2] / "docs" / "python.md"
    tutorial = page.read_text().split("## Tutorial", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"^```python\n(.*?)^```", tutorial, re.M | re.S)
    assert len(blocks) >= 4
    monkeypatch.chdir(tmp_path)
    scope = {}
    for k, block in enumerate(blocks):
        exec(compile(block, f"docs/python.md, tutorial block {k + 1}", "exec"), scope)
    assert (tmp_path / "creature.svg").read_text().startswith("<svg")
    assert "Segmentation" in capsys.readouterr().out
