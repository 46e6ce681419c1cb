#!/usr/bin/python3
"""Validates every graph file in the tree (graphs/, tests/graphs/) against graphs/graph.schema.json."""
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "graphs/graph.schema.json").read_text())
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)
files = sorted(p for d in ("graphs", "tests/graphs") for p in (root / d).glob("*.json")
               if p.name != "graph.schema.json")
failed = 0
for path in files:
    errors = list(validator.iter_errors(json.loads(path.read_text())))
    for e in errors:
        print(f"{path.relative_to(root)}: {'/'.join(map(str, e.path)) or '(top)'}: {e.message}")
    failed += bool(errors)
# The schema must also reject a graph with a misspelt field: a validator that accepts
# everything would pass every file above.
bad = {"passes": [{"name": "a", "type": "forward", "parms": {}}], "outputs": ["a.color"]}
if validator.is_valid(bad):
    print("schema accepted a pass with an unknown field 'parms'")
    failed += 1
print(f"{len(files)} graph files checked, {failed} failed")
sys.exit(1 if failed or not files else 0)
