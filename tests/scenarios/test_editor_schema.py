#!/usr/bin/python3
"""The JSON Schema of `rocketsim schema` (and `--campaign`) against real files.

Run:  ROCKETSIM_BINARY=build/apps/rocketsim /usr/bin/python3 tests/scenarios/test_editor_schema.py [-v]

Checks the schemas themselves (Draft202012Validator.check_schema), that every shipped
scenario (scenarios/data/*.yaml, as written and as `rocketsim check --print` resolves it) and
every shipped campaign (scenarios/campaigns/*.yaml) validates, and that bad files (an unknown
key, a wrong type, a value out of range, a missing required key, two keys of which one may be
given, a key of another choice) are refused both by the schema and by `rocketsim check`.
YAML is read as a YAML 1.2 language server reads it (1e-6 is a number, yes is a string).
Exits non-zero on any failure.
"""

import copy
import glob
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import jsonschema
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
BINARY = os.environ.get("ROCKETSIM_BINARY", "")


class Yaml12Loader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 core-schema booleans and floats (as language servers read)."""


Yaml12Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag not in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:float")]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
Yaml12Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|false)$"),
                                   list("tf"))
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
               r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"),
    list("-+0123456789."))


def load_yaml(text):
    return yaml.load(text, Loader=Yaml12Loader)


def run(*args, check=True):
    p = subprocess.run([BINARY, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"rocketsim {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def schema_of(campaign):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "schema.json")
        run("schema", *(["--campaign"] if campaign else []), "--out", path)
        with open(path) as f:
            return json.load(f)


def errors(validator, doc):
    return [e.message for e in validator.iter_errors(doc)]


class EditorSchema(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not BINARY:
            raise unittest.SkipTest("ROCKETSIM_BINARY is not set")
        cls.scenario_schema = schema_of(False)
        cls.campaign_schema = schema_of(True)
        jsonschema.Draft202012Validator.check_schema(cls.scenario_schema)
        jsonschema.Draft202012Validator.check_schema(cls.campaign_schema)
        cls.scenario = jsonschema.Draft202012Validator(cls.scenario_schema)
        cls.campaign = jsonschema.Draft202012Validator(cls.campaign_schema)
        # A complete scenario (no base:) to make bad ones from.
        cls.full = load_yaml(run("check", "paper_no_fault", "--print").stdout)

    def test_stdout_is_the_same_schema(self):
        self.assertEqual(json.loads(run("schema").stdout), self.scenario_schema)
        self.assertEqual(json.loads(run("schema", "--campaign").stdout), self.campaign_schema)

    def test_shipped_scenarios_validate_as_written_and_resolved(self):
        files = sorted(glob.glob(os.path.join(ROOT, "scenarios", "data", "*.yaml")))
        self.assertGreater(len(files), 10)
        for path in files:
            name = os.path.basename(path)[:-5]
            with self.subTest(scenario=name):
                with open(path) as f:
                    self.assertEqual(errors(self.scenario, load_yaml(f.read())), [])
                resolved = load_yaml(run("check", path, "--print").stdout)
                self.assertNotIn("base", resolved)
                self.assertEqual(errors(self.scenario, resolved), [])

    def test_shipped_campaigns_validate(self):
        files = sorted(glob.glob(os.path.join(ROOT, "scenarios", "campaigns", "*.yaml")))
        self.assertGreater(len(files), 2)
        for path in files:
            with self.subTest(campaign=os.path.basename(path)):
                with open(path) as f:
                    self.assertEqual(errors(self.campaign, load_yaml(f.read())), [])

    def refused(self, doc, what):
        """The schema and `rocketsim check` both refuse `doc`."""
        self.assertNotEqual(errors(self.scenario, doc), [], f"schema accepts {what}")
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.yaml")
            with open(path, "w") as f:
                yaml.safe_dump(doc, f)
            p = run("check", path, check=False)
            self.assertEqual(p.returncode, 2, f"rocketsim check accepts {what}: {p.stderr}")

    def test_bad_scenarios_are_refused(self):
        def variant(edit):
            doc = copy.deepcopy(self.full)
            edit(doc)
            return doc

        stage = lambda d: d["vehicle"]["stages"][0]
        self.refused(variant(lambda d: d.update(colour="red")), "an unknown key")
        self.refused(variant(lambda d: d.update(duration_s="long")), "a string for a number")
        self.refused(variant(lambda d: d.update(duration_s=0)), "duration_s 0")
        self.refused(variant(lambda d: d.update(seed=1.5)), "a fractional seed")
        self.refused(variant(lambda d: d.pop("initial")), "no initial section")
        self.refused(variant(lambda d: d["environment"].update(atmosphere="mars")),
                     "an atmosphere not among the choices")
        self.refused(variant(lambda d: stage(d)["engine"].update(
            thrust_table={"time_s": [0, 1], "thrust_vac_N": [1, 1]})),
            "thrust_vac_N and thrust_table")
        self.refused(variant(lambda d: stage(d)["engine"].pop("isp_vac_s")),
                     "neither isp_vac_s nor mass_flow_kg_s")
        self.refused(variant(lambda d: d["environment"].update(wind={"mode": "constant"})),
                     "a constant wind without ned_m_s")
        self.refused(variant(lambda d: d["environment"].update(
            wind={"mode": "none", "ned_m_s": [1, 2, 3]})), "ned_m_s with wind mode none")
        self.refused(variant(lambda d: d["imu"].update(faults=[
            {"channel": "gyro", "sensor": 1, "type": "step", "onset_s": 1, "factor": 2}])),
            "factor on a step fault")
        self.refused(variant(lambda d: d["fdi"]["gyro"].update(pfa=1e-6, threshold=40)),
                     "pfa and threshold")
        self.refused(variant(lambda d: d["imu"].update(gyro_axes="cube")), "an unknown layout")

    def test_files_with_base_need_no_required_keys(self):
        self.assertEqual(errors(self.scenario, {"base": "paper_no_fault", "duration_s": 10}), [])
        self.assertEqual(errors(self.scenario, {"base": "paper_accel_step", "fdi": None}), [])
        self.assertEqual(
            errors(self.scenario,
                   {"base": "paper_accel_step", "fdi": {"accel": {"pfa": None, "threshold": 40}}}),
            [])
        self.assertNotEqual(errors(self.scenario, {"base": "paper_no_fault", "duration_s": -1}),
                            [])
        self.assertNotEqual(errors(self.scenario, {"base": "paper_no_fault", "colour": 1}), [])

    def test_bad_campaigns_are_refused(self):
        with open(os.path.join(ROOT, "scenarios", "campaigns", "fdi_rates.yaml")) as f:
            good = load_yaml(f.read())
        for edit, what in [
            (lambda d: d.update(runs=0), "runs 0"),
            (lambda d: d.pop("configurations"), "no configurations"),
            (lambda d: d.update(colour="red"), "an unknown key"),
            (lambda d: d.update(faults={**d.get("faults", {}), "channels": ["magnetometer"]}),
             "an unknown channel"),
        ]:
            doc = copy.deepcopy(good)
            edit(doc)
            self.assertNotEqual(errors(self.campaign, doc), [], what)


if __name__ == "__main__":
    unittest.main()
