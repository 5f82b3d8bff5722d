# The Python module andi (req~python-package~1), run by ctest as "python: pytest tests/python"
# with PYTHONPATH=<build>/python (tests/CMakeLists.txt).
# [itest->req~python-package~1]
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import andi


def lyapunov(A, Q):
    """eq14 in numpy: A^T P + P A = -Q through the Kronecker form of the Lyapunov operator."""
    n = A.shape[0]
    I = np.eye(n)
    K = np.kron(I, A.T) + np.kron(A.T, I)  # vec(A^T P + P A), vec stacking columns
    P = np.linalg.solve(K, -Q.reshape(-1, order="F")).reshape((n, n), order="F")
    return (P + P.T) / 2


def my_eq14(inputs):
    return {"P": lyapunov(inputs["A"], inputs["Q"])}


def test_items_lists_the_registry():
    items = andi.items()
    for known in ("eq14", "fig3", "thm1", "atmosphere"):
        assert known in items
    assert len(items) == len(set(items))


def test_schema_describes_inputs_and_outputs():
    schema = andi.schema("eq14")
    assert schema["item"] == "eq14"
    assert [f["name"] for f in schema["inputs"]] == ["A", "Q"]
    assert [f["name"] for f in schema["outputs"]] == ["P"]
    for field in schema["inputs"] + schema["outputs"]:
        for key in ("name", "kind", "shape", "unit", "description"):
            assert key in field
    assert schema["tolerance"]["rtol"] > 0
    assert any(f.get("nullable") for item in andi.items() for f in andi.schema(item)["outputs"])


def test_eval_eq14_hand_case():
    out = andi.eval("eq14", {"A": np.diag([-1.0, -2.0]), "Q": [[1, 0], [0, 1]]})
    P = out["P"]
    assert isinstance(P, np.ndarray) and P.dtype == np.float64 and P.shape == (2, 2)
    np.testing.assert_allclose(P, [[0.5, 0.0], [0.0, 0.25]], rtol=0, atol=1e-15)


def test_eval_numbers_are_floats():
    out = andi.eval("fig3", {"pitch_rad": 0.1, "yaw_rad": 0, "radius_rad": 0.3})
    assert type(out["pitch_rad"]) is float and type(out["yaw_rad"]) is float
    assert out["pitch_rad"] == pytest.approx(0.1, abs=1e-15)


def test_bad_input_raises_with_the_librarys_message():
    # The messages andi eval prints after "andi: error: " for the same input.
    with pytest.raises(andi.EvalInputError) as err:
        andi.eval("eq14", {"A": -np.eye(2)})
    assert str(err.value) == "eval eq14: input 'Q' is missing (matrix, n x n, SI)"
    assert isinstance(err.value, andi.Error) and isinstance(err.value, Exception)
    with pytest.raises(andi.EvalInputError, match=r"^eval eq14: input 'Q' \[1\]\[1\] must be a number, got \"x\"$"):
        andi.eval("eq14", {"A": -np.eye(2), "Q": [[1, 0], [0, "x"]]})
    with pytest.raises(andi.EvalInputError, match="A is not Hurwitz"):
        andi.eval("eq14", {"A": np.eye(2), "Q": np.eye(2)})
    with pytest.raises(andi.Error, match="nosuchitem"):
        andi.eval("nosuchitem", {})
    with pytest.raises(TypeError, match=r"inputs\['A'\] is a object"):
        andi.eval("eq14", {"A": object(), "Q": np.eye(2)})


def test_conform_passes_a_correct_implementation():
    report = andi.conform("eq14", my_eq14)
    assert report["ok"], report["summary"]
    assert report["vectors"] >= 20 and report["failures"] == 0 and report["failed"] == []
    assert report["summary"].startswith("ok   eq14: %d vectors, 0 failed" % report["vectors"])


def test_conform_fails_a_sign_flipped_implementation():
    report = andi.conform("eq14", lambda inputs: {"P": -my_eq14(inputs)["P"]})
    assert not report["ok"]
    assert report["failures"] == report["vectors"] > 0
    assert report["failed"][0]["worst_field"] == "P"
    assert report["summary"].startswith("FAIL eq14: ")
    assert "sign flipped" in report["summary"]


def test_conform_reports_a_missing_field():
    report = andi.conform("eq14", lambda inputs: {})
    assert not report["ok"] and report["failures"] == report["vectors"]
    assert any("'P'" in p for p in report["failed"][0]["problems"])


def test_conform_takes_another_vector_folder(tmp_path):
    with pytest.raises(andi.Error, match="eq14.json"):
        andi.conform("eq14", my_eq14, vectors=str(tmp_path))
    assert andi.conform("eq14", my_eq14, vectors=andi.vectors_dir)["ok"]


# dsn~python-compare-run~1: runs and comparisons.
# [itest->dsn~python-compare-run~1]
# [itest->dsn~run-request~1]
GOLDEN = pathlib.Path(andi.vectors_dir).parent


def test_scenarios_and_parameters_are_the_command_lines():
    names = [s["name"] for s in andi.scenarios()]
    assert "sim1" in names and "wingrock" in names and len(names) == len(set(names))
    assert {s["kind"] for s in andi.scenarios()} == {"F-15", "wing rock"}
    roll_q = next(p for p in andi.parameters() if p["name"] == "controller.roll_q")
    assert roll_q["unit"] == "1/s" and roll_q["low"] == 0 and roll_q["low_open"] and roll_q["high"] == 1000
    assert roll_q["default"] == pytest.approx(37.03703703703704, rel=1e-15)
    assert [p["name"] for p in andi.parameters()][:3] == ["adaptation", "rss", "tvc"]


@pytest.fixture(scope="module")
def sim1_cli(tmp_path_factory):
    """andi run sim1 for 2 s with two changes, written by the command line."""
    out = tmp_path_factory.mktemp("cli") / "sim1.csv"
    done = subprocess.run([os.environ["ANDI_EXE"], "run", "sim1", "--duration-s", "2", "--no-tvc", "--set",
                           "controller.roll_q=10", "--out", str(out)], check=True, capture_output=True, text=True)
    return out, done.stdout


def test_run_is_the_command_lines_run_value_for_value(sim1_cli):
    sim1_cli, stdout = sim1_cli
    run = andi.run("sim1", duration_s=2.0, parameters={"tvc": False, "controller.roll_q": 10})
    log = run["log"]
    header = sim1_cli.read_text().splitlines()[0].split(",")
    assert list(log) == header
    cli = np.loadtxt(sim1_cli, delimiter=",", skiprows=1)
    assert cli.shape == (201, len(header))
    for c, name in enumerate(header):
        assert log[name].dtype == np.float64 and log[name].shape == (201,)
        np.testing.assert_array_equal(log[name], cli[:, c], err_msg=name)  # 17 digits: every double exactly
    meta = json.loads(sim1_cli.with_suffix(".json").read_text())
    assert run["metadata"] == meta
    changed = {c["name"] for c in run["metadata"]["changed_from_scenario"]}
    assert changed == {"duration_s", "tvc", "controller.roll_q"}
    assert run["summary"] and stdout.startswith(run["summary"])  # the command prints the summary first
    # The comparison of the two is exact, column by column.
    report = andi.compare(str(sim1_cli), log)
    assert report["within"] and report["grid_ok"] and report["tolerances"] == "none given: exact comparison"
    assert all(c["worst_error"] == 0 and c["within"] for c in report["columns"])
    assert report["worst"] is None or next(c for c in report["columns"] if c["column"] == report["worst"])["worst_excess"] == 0
    assert report["first_departure"] is None


def test_run_refuses_what_the_scenario_does_not_take():
    with pytest.raises(andi.Error, match=r"^unknown scenario 'sim3'"):
        andi.run("sim3")
    with pytest.raises(andi.Error, match=r"parameter rss applies to the F-15 scenarios; 'wingrock' takes adaptation, "
                                         r"seed and plant_substeps"):
        andi.run("wingrock", parameters={"rss": 0})
    with pytest.raises(andi.Error, match=r"parameter controller.roll_q = 0 \(1/s\) is not in \(0, 1000\]"):
        andi.run("sim1", parameters={"controller.roll_q": 0})
    with pytest.raises(andi.Error, match=r"duration 2000 s of 'sim1' is not in \[0.01, 1000\] s"):
        andi.run("sim1", duration_s=2000)
    with pytest.raises(andi.Error, match="a log interval of 3 frames applies to the F-15 scenarios only"):
        andi.run("wingrock", log_every=3)
    with pytest.raises(TypeError, match="parameter 'seed' is a str, not a number"):
        andi.run("wingrock", parameters={"seed": "7"})


def test_wing_rock_run_takes_its_three_parameters():
    a = andi.run("wingrock", duration_s=0.5, parameters={"adaptation": 0, "seed": 3, "plant_substeps": 20})
    assert a["metadata"]["plant_substeps"] == 20 and a["metadata"]["seed"] == 3
    assert a["log"]["t_s"].shape == (51,) and a["log"]["t_s"][-1] == pytest.approx(0.5, abs=1e-12)


def test_compare_a_golden_file_with_its_own_tolerances_and_a_departure_named():
    ref = GOLDEN / "wingrock.approved.csv"
    same = andi.compare(ref, ref)  # a pathlib.Path
    assert same["within"] and same["tolerances"] == "the golden case's own, from %s" % (GOLDEN / "wingrock.json")
    header = ref.read_text().splitlines()[0].split(",")
    data = np.loadtxt(ref, delimiter=",", skiprows=1)
    other = {name: data[:, c].copy() for c, name in enumerate(header)}
    column = header[3]
    other[column][100:] += 1.0  # far outside atol 1e-12 + rtol 1e-7 of the column's range
    bad = andi.compare(str(ref), other)
    assert not bad["within"] and bad["grid_ok"] and bad["worst"] == column
    assert bad["first_departure"] == column
    row = next(c for c in bad["columns"] if c["column"] == column)
    assert not row["within"] and row["worst_error"] == pytest.approx(1.0, rel=1e-9)
    assert row["first_outside_time"] == pytest.approx(data[100, 0], abs=1e-12)
    assert column in bad["report"]
    # Tolerances as a dict, wide enough, and a map of another tool's names onto ours.
    wide = andi.compare(str(ref), other, tolerances={"default": {"atol": 2.0, "rtol": 0.0}})
    assert wide["within"] and wide["tolerances"] == "given as a dict (tolerances=)"
    renamed = dict(("their_" + k if k == column else k, v) for k, v in other.items())
    mapped = andi.compare(str(ref), renamed, map={"their_" + column: column},
                          tolerances={"default": {"atol": 2.0, "rtol": 0.0}})
    assert mapped["within"]
    unmapped = andi.compare(str(ref), renamed, tolerances={"default": {"atol": 2.0, "rtol": 0.0}})
    assert not unmapped["grid_ok"] and unmapped["problems"]


def test_compare_refuses_unusable_logs_naming_them(tmp_path):
    good = {"t_s": [0.0, 0.01], "x": [1.0, 2.0]}
    with pytest.raises(ValueError, match=r"column 'x' of other has 1 rows, column 't_s' 2"):
        andi.compare(good, {"t_s": [0.0, 0.01], "x": [1.0]})
    with pytest.raises(ValueError, match=r"column 'x' of ref is not finite at row 1 \(nan\)"):
        andi.compare({"t_s": [0.0, 0.01], "x": [1.0, float("nan")]}, good)
    with pytest.raises(ValueError, match=r"column 'x' of ref is not a 1-D array of numbers"):
        andi.compare({"t_s": [0.0, 0.01], "x": [[1.0], [2.0]]}, good)
    with pytest.raises(TypeError, match=r"other is a int; give a CSV file's path or a dict of columns"):
        andi.compare(good, 3)
    with pytest.raises(andi.Error, match="nosuch.csv"):
        andi.compare(str(tmp_path / "nosuch.csv"), good)
    assert andi.compare(good, good)["within"]
