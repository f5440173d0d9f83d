#!/usr/bin/env python3
"""sdfc's JSON outputs against their schemas (schemas/*.schema.json).

Runs the sdfc binary as a user would: the reflection of every example scene
(specialized, interpreter, a scene grid's binding 1, every --target-env), and
the JSON and SARIF diagnostics of every scene in tests/compiler/diagnostics/.
Each document must validate; a few facts the schema cannot say are checked
too. Usage: check_outputs.py SDFC_BINARY SOURCE_DIR
"""
import json
import pathlib
import subprocess
import sys
import tempfile

import jsonschema

sdfc, source = sys.argv[1], pathlib.Path(sys.argv[2])
failures = []


def fail(what):
    failures.append(what)
    print("FAIL:", what)


def validator(name):
    schema = json.loads((source / "schemas" / name).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def run(args, stream="stdout"):
    p = subprocess.run([sdfc] + args, capture_output=True, text=True)
    return p.returncode, p.stdout if stream == "stdout" else p.stderr


def check(v, doc, what):
    errors = sorted(v.iter_errors(doc), key=lambda e: list(e.path))
    for e in errors[:5]:
        fail(f"{what}: {'/'.join(map(str, e.path))}: {e.message}")
    return not errors


reflection = validator("reflection.schema.json")
diagnostics = validator("diagnostics.schema.json")
documents = 0

with tempfile.TemporaryDirectory() as tmp:
    grid = pathlib.Path(tmp) / "grid.sdf"
    grid.write_text("".join(f"sphere {{ radius 0.4; position {i % 10 * 1.5 - 7} 0 {i // 10 * 1.5 - 4} }}\n" for i in range(40)))
    scenes = [(p, []) for p in sorted((source / "examples").glob("*.sdf"))]
    scenes += [(source / "examples" / "showcase.sdf", ["--backend", "interpret"]),
               (grid, ["--scene-grids", "always"])]
    scenes += [(source / "examples" / "blends.sdf", ["--target-env", env])
               for env in ("vulkan1.0", "vulkan1.2", "vulkan1.3")]
    for scene, flags in scenes:
        what = f"{scene.name} {' '.join(flags)}".strip()
        code, out = run([str(scene), "--emit", "reflection"] + flags)
        if code != 0:
            fail(f"{what}: sdfc exited {code}")
            continue
        doc = json.loads(out)
        documents += 1
        if not check(reflection, doc, what):
            continue
        # The push constants tile the block without overlap, in order.
        end = 0
        for m in doc["push_constants"]["members"]:
            if m["offset"] < end:
                fail(f"{what}: push constant {m['name']} overlaps the one before")
            end = m["offset"] + m["bytes"]
        if end > doc["push_constants"]["bytes"]:
            fail(f"{what}: push constants run past the block")
        params = next(m for m in doc["push_constants"]["members"] if m["name"] == "params")
        for p in doc["parameters"]:
            if p["offset"] != params["offset"] + 4 * p["slot"] or not p["min"] <= p["default"] <= p["max"]:
                fail(f"{what}: parameter {p['name']} has a wrong offset or a default outside its range")
        if ("grid" in scene.name or "interpret" in flags) and len(doc["bindings"]) != 2:
            fail(f"{what}: the scene buffer's binding is missing")

    bad = sorted((source / "tests" / "compiler" / "diagnostics").glob("*.sdf"))
    bad.append(pathlib.Path(tmp) / "missing.sdf")
    for scene in bad:
        code, err = run([str(scene), "-o", str(pathlib.Path(tmp) / "x.spv"), "--diagnostics-format=json"], "stderr")
        doc = json.loads(err)
        documents += 1
        check(diagnostics, doc, f"{scene.name} (json)")
        if (code != 0) != (doc["errors"] > 0):
            fail(f"{scene.name}: exit status {code} with {doc['errors']} errors")
        unclassified = [d["message"] for d in doc["diagnostics"] if d["code"] == "E000"]
        if unclassified:
            fail(f"{scene.name}: diagnostics without a code: {unclassified[:3]}")
        code, err = run([str(scene), "-o", str(pathlib.Path(tmp) / "x.spv"), "--diagnostics-format=sarif"], "stderr")
        sarif = json.loads(err)
        documents += 1
        results = sarif["runs"][0]["results"]
        rules = sarif["runs"][0]["tool"]["driver"]["rules"]
        if sarif["version"] != "2.1.0" or len(results) != len(doc["diagnostics"]):
            fail(f"{scene.name} (sarif): {len(results)} results for {len(doc['diagnostics'])} diagnostics")
        for r in results:
            if rules[r["ruleIndex"]]["id"] != r["ruleId"]:
                fail(f"{scene.name} (sarif): ruleIndex does not name ruleId {r['ruleId']}")

print(f"{documents} documents checked, {len(failures)} failures")
sys.exit(1 if failures else 0)
