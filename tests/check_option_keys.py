#!/usr/bin/env python3
"""tests/check_option_keys.py INCLUDE_DIR: every option's key is its C++ field's name.

An options struct declares each option once, visit("key", o.field, option_spec{...}) in its
fields() (include/arges/parameters.hpp); the key is the field's name, so that the database
record, the tool's flag (--key with '-' for '_') and the Python keyword are that name. This
scans every header for visit("key", o.a.b ...) and fails on a key that is not the last name of
the field."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
visit = re.compile(r'visit\(\s*"([^"]+)"\s*,\s*o\.([\w.]+)')
bad, seen = [], 0
for path in sorted(root.rglob("*.hpp")):
    rel = path.relative_to(root).as_posix()
    if rel == "arges/parameters.hpp":  # its doc's example
        continue
    for key, field in visit.findall(path.read_text()):
        seen += 1
        if key != field.split(".")[-1]:
            bad.append(f"{rel}: key \"{key}\" for the field {field}")
if not seen:
    sys.exit("no option declarations found under " + str(root))
if bad:
    sys.exit("keys that are not their fields' names:\n  " + "\n  ".join(bad))
print(f"{seen} option declarations, each key its field's name")
