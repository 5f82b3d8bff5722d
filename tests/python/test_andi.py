# The Python module andi (req~python-package~1), run by ctest as "python: pytest tests/python"
# with PYTHONPATH=<build>/python (tests/CMakeLists.txt).
# [itest->req~python-package~1]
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
