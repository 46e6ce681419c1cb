#!/usr/bin/python3
"""Validates every graph file in the tree (graphs/, tests/graphs/) against graphs/graph.schema.json,
and every bench file's camera and background overrides against the fields the schema lists."""
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "graphs/graph.schema.json").read_text())
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)
files = sorted(p for d in ("graphs", "tests/graphs") for p in (root / d).glob("*.json")
               if not p.name.endswith(".schema.json"))
failed = 0
for path in files:
    errors = list(validator.iter_errors(json.loads(path.read_text())))
    for e in errors:
        print(f"{path.relative_to(root)}: {'/'.join(map(str, e.path)) or '(top)'}: {e.message}")
    failed += bool(errors)
# A bench file sets camera and background fields by --set: each must be one the schema lists.
benches = sorted((root / "bench").glob("*.json"))
for path in benches:
    bench = json.loads(path.read_text())
    for entry in bench.get("scenes", []) + bench.get("configs", []) + [bench.get("reference", {})]:
        for override in entry.get("set", []):
            key = override.split("=", 1)[0]
            block, _, field = key.partition(".")
            if block in ("camera", "background") and field not in schema["properties"][block]["properties"]:
                print(f"{path.relative_to(root)}: --set {key}: not a field of graph.schema.json's {block}")
                failed += 1
# The schema must also reject a graph with a misspelt field: a validator that accepts
# everything would pass every file above.
bad = {"passes": [{"name": "a", "type": "forward", "parms": {}}], "outputs": ["a.color"]}
if validator.is_valid(bad):
    print("schema accepted a pass with an unknown field 'parms'")
    failed += 1
# Every shot file against graphs/shot.schema.json, which must reject a misspelt key field.
shot_schema = json.loads((root / "graphs/shot.schema.json").read_text())
jsonschema.Draft7Validator.check_schema(shot_schema)
shot_validator = jsonschema.Draft7Validator(shot_schema)
shots = sorted(p for d in ("shots", "bench/shots") for p in (root / d).glob("*.json"))
for path in shots:
    for e in shot_validator.iter_errors(json.loads(path.read_text())):
        print(f"{path.relative_to(root)}: {'/'.join(map(str, e.path)) or '(top)'}: {e.message}")
        failed += 1
if shot_validator.is_valid({"frames": 2, "keys": [{"t": 0, "fnumber": 2}]}):
    print("shot schema accepted a key with an unknown field 'fnumber'")
    failed += 1
print(f"{len(files)} graph files, {len(benches)} bench files and {len(shots)} shots checked, "
      f"{failed} failed")
sys.exit(1 if failed or not files or not benches or not shots else 0)
