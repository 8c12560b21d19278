#!/usr/bin/env python3
"""Every path a comment or a doc cites exists.

Reads the project's sources (their comments) and its Markdown pages, and fails naming each
citation that leads nowhere:
  - a Markdown link [text](target) or [text](target#anchor) of README.md and docs/: the target
    file, relative to the page, and the anchor, a heading of the target page (GitHub's slugs);
  - a path named in a comment of a source or script, or in a Markdown page's text
    (`segmentation/segment.hpp`, docs/results.md, tests/test_emd.cpp): a file of the project,
    found from the root, include/arges/, include/arges/cgal/, include/, the citing file's folder
    or docs/, or else a file of the project whose path ends with it (`merge_tree/cut.hpp`); a
    bare name (`segmenter.hpp`), a file of that name anywhere in the project.
Paths outside the project (the benchmark's data, a system's headers) are not checked.

    cited_paths_test.py [ROOT]
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent).resolve()
SOURCES = ["include", "examples", "python", "tests", "benchmarks", "fuzz", "scripts", "cmake", ".ci"]
SUFFIXES = {".hpp", ".ipp", ".cpp", ".inl", ".py", ".pyi", ".sh", ".cmake", ".txt", ""}
CITED = re.compile(r"(?<![\w./*<>-])((?:\.\./)*[\w.-]+(?:/[\w.-]+)*\.(?:hpp|ipp|cpp|inl|md|pyi|py|sh|cmake))(?![\w])(#[\w-]+)?")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
# Files outside the sources that they name on purpose: LEMON's package file, the benchmark's
# own tools, the package file CMake generates.
EXTERNAL = {"lemonConfig.cmake", "limb_counts.py", "argesConfig.cmake"}
SEARCH = [ROOT, ROOT / "include" / "arges", ROOT / "include" / "arges" / "cgal", ROOT / "include", ROOT / "docs"]


def slug(heading):
    """GitHub's anchor of a Markdown heading."""
    s = heading.strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def fence(line, in_code):
    """Whether `line` opens or closes a fenced code block (CommonMark: a closing fence has no
    info string), given whether one is open."""
    stripped = line.strip()
    return stripped.startswith("```") and (not in_code or stripped == "```")


def anchors(page):
    out = set()
    in_code = False
    for line in page.read_text(encoding="utf-8").splitlines():
        if fence(line, in_code):
            in_code = not in_code
        elif not in_code and line.startswith("#"):
            out.add(slug(line.lstrip("#")))
        for a in re.findall(r'<a (?:name|id)="([^"]+)"', line):
            out.add(a)
    return out


NAMES = None


def project_names():
    """The names of the project's files (a bare name cites one of them wherever it lies)."""
    global NAMES
    if NAMES is None:
        NAMES = set()
        for top in ROOT.iterdir():
            if top.name != ".git" and not top.name.startswith("build"):
                NAMES |= {top.name} | {p.name for p in top.rglob("*")} if top.is_dir() else {top.name}
    return NAMES


PATHS = None


def project_paths():
    global PATHS
    if PATHS is None:
        PATHS = [p.relative_to(ROOT).as_posix() for top in ROOT.iterdir()
                 if top.is_dir() and top.name != ".git" and not top.name.startswith("build")
                 for p in top.rglob("*")]
    return PATHS


def resolve(cited, citing):
    if cited in EXTERNAL:
        return None
    if "/" not in cited:
        return ROOT if cited in project_names() else False
    if cited.startswith("../"):
        p = (citing.parent / cited).resolve()
        return p if ROOT in p.parents else None  # outside the project: not checked
    for base in [citing.parent] + SEARCH:
        if (base / cited).exists():
            return base / cited
    # A path within a folder the text names (merge_tree/cut.hpp in segmentation/): a file of
    # the project whose path ends with it.
    return next((ROOT / p for p in project_paths() if p.endswith("/" + cited)), False)


def comment_text(path):
    """The comment lines of a source (// and /// in C++, # in Python, shell and CMake), with
    their line numbers; docstrings of Python files count as comments too."""
    text = path.read_text(encoding="utf-8", errors="replace")
    marker = "//" if path.suffix in {".hpp", ".ipp", ".cpp", ".inl"} else "#"
    in_doc = False
    for n, line in enumerate(text.splitlines(), 1):
        if path.suffix in {".py", ".pyi"} and line.count('"""') % 2 == 1:
            in_doc = not in_doc
            yield n, line
            continue
        if in_doc:
            yield n, line
        elif marker in line:
            yield n, line[line.index(marker):]


def main():
    problems = []
    for page in [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md")):
        in_code = False
        for line in page.read_text(encoding="utf-8").splitlines():
            in_code ^= fence(line, in_code)
        if in_code:
            problems.append(f"{page.relative_to(ROOT)}: a code block is never closed")
    pages = [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md"))
    anchor_cache = {}
    for page in pages:
        in_code = False
        for n, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
            if fence(line, in_code):
                in_code = not in_code
                continue
            for target in LINK.findall(line):
                if re.match(r"[a-z]+:", target):
                    continue  # https:, mailto:
                file, _, anchor = target.partition("#")
                dest = (page.parent / file).resolve() if file else page
                if not dest.exists():
                    problems.append(f"{page.relative_to(ROOT)}:{n}: links to {target}, which does not exist")
                elif anchor and dest.suffix == ".md":
                    if dest not in anchor_cache:
                        anchor_cache[dest] = anchors(dest)
                    if anchor not in anchor_cache[dest]:
                        problems.append(f"{page.relative_to(ROOT)}:{n}: links to {target}: no heading #{anchor}")
            if in_code:
                continue
            for cited, _ in CITED.findall(LINK.sub("", line)):
                if resolve(cited, page) is False:
                    problems.append(f"{page.relative_to(ROOT)}:{n}: cites {cited}, which does not exist")
    for folder in SOURCES:
        for path in sorted((ROOT / folder).rglob("*")):
            if not path.is_file() or path.suffix not in SUFFIXES or "corpus" in path.parts:
                continue
            if path.suffix == "" and not path.read_bytes().startswith(b"#!"):
                continue
            for n, line in comment_text(path):
                for cited, anchor in CITED.findall(line):
                    found = resolve(cited, path)
                    if found is False:
                        problems.append(f"{path.relative_to(ROOT)}:{n}: cites {cited}, which does not exist")
                    elif found and anchor and found.suffix == ".md":
                        if found not in anchor_cache:
                            anchor_cache[found] = anchors(found)
                        if anchor[1:] not in anchor_cache[found]:
                            problems.append(f"{path.relative_to(ROOT)}:{n}: cites {cited}{anchor}: no such heading")
    for p in problems:
        print(p)
    print(f"cited paths: {len(problems)} citation(s) lead nowhere" if problems else "cited paths: all lead somewhere")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
