"""RunResult holds every column of its CSV (the real plant's too) and exports them: arrays(),
columns, to_pandas() (the CSV's DataFrame) and to_mat() (MATLAB); pandas and scipy are
optional, and their absence is an ImportError that names the Debian package."""
import sys

import numpy as np
import pytest

from bindings_support import REPO, extension

extension()
import uuvtrack  # noqa: E402

HELIX_REAL = REPO / "scenarios" / "bluerov2" / "helix-real-plant.yaml"


@pytest.fixture(scope="module")
def real_plant(tmp_path_factory):
    """fdo-ntsmc on the real-plant helix (thrusters, a current, 10 Hz sensors), and its folder."""
    runs = uuvtrack.run(HELIX_REAL, ["fdo-ntsmc"])
    folder = tmp_path_factory.mktemp("helix") / "run"
    runs.to_folder(folder)
    return runs["fdo-ntsmc"], folder


def csv_of(folder, name):
    """(header, values) of a run CSV as the CLI writes it."""
    lines = [line for line in (folder / f"{name}.csv").read_text().splitlines()
             if not line.startswith("#")]
    header = lines[0].split(",")
    values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    return header, values


def test_arrays_hold_every_csv_column_of_the_real_plant(real_plant):
    result, folder = real_plant
    header, values = csv_of(folder, "fdo-ntsmc")
    assert result.columns == header
    arrays = result.arrays()
    for name in ("f", "residual", "v_c", "eta_m", "nu_m"):
        assert name in arrays, name
    assert arrays["f"].shape[1] == len(result.thruster_names) == 8
    order = ["t"] + list(uuvtrack.core.LOG_ARRAYS)[1:] + ["f", "residual", "v_c", "eta_m", "nu_m"]
    stacked = np.column_stack([arrays[name] for name in order])
    assert stacked.shape == values.shape
    # The CSV writes the shortest round-trip form: the values are the same doubles.
    np.testing.assert_array_equal(stacked, values)
    assert set(arrays) == set(order)
    # The named columns: thruster forces, measured pose, current.
    # t, then 12 groups of six (delta_true_* beside delta_*: a current acts), then f_*.
    assert header.index("delta_true_x") == header.index("delta_x") + 6
    assert header.index("f_t1") == 1 + 12 * 6
    np.testing.assert_array_equal(result.f[:, 0], values[:, header.index("f_t1")])
    np.testing.assert_array_equal(result.eta_m[:, 2], values[:, header.index("z_m")])
    np.testing.assert_array_equal(result.v_c[:, 0], values[:, header.index("vc_n")])
    assert np.abs(result.f).max() > 0  # the thrusters pushed
    assert not np.array_equal(result.eta_m, result.eta)  # the sensors are not ideal


def test_an_ideal_plant_has_no_plant_arrays():
    s = uuvtrack.load_scenario(REPO / "scenarios" / "paper" / "condition1.yaml")
    r = uuvtrack.run(s, ["bsmc"])["bsmc"]
    assert r.f is None and r.v_c is None and r.eta_m is None
    assert set(r.arrays()) == {"t"} | set(list(uuvtrack.core.LOG_ARRAYS)[1:])
    assert r.thruster_names == []
    assert len(r.columns) == 1 + 11 * 5


def test_to_pandas_is_the_csv(real_plant):
    pandas = pytest.importorskip("pandas")
    result, folder = real_plant
    frame = result.to_pandas()
    expected = pandas.read_csv(folder / "fdo-ntsmc.csv", comment="#", float_precision="round_trip")
    assert list(frame.columns) == list(expected.columns)
    np.testing.assert_array_equal(frame.to_numpy(), expected.to_numpy())


def test_to_mat_round_trips(real_plant, tmp_path):
    scipy_io = pytest.importorskip("scipy.io")
    result, _ = real_plant
    path = result.to_mat(tmp_path / "helix.mat")
    assert path.is_file() and not list(tmp_path.glob(".*"))  # no temporary left
    mat = scipy_io.loadmat(path)
    for name, a in result.arrays().items():
        np.testing.assert_array_equal(mat[name], a.reshape(-1, 1) if a.ndim == 1 else a)
    assert [str(x[0]) for x in mat["thruster_names"].ravel()] == result.thruster_names
    assert [str(x[0]) for x in mat["dofs"].ravel()] == result.dofs
    assert str(mat["controller"][0]) == "fdo-ntsmc"


@pytest.mark.parametrize("module, method, package", [
    ("pandas", "to_pandas", "python3-pandas"),
    ("scipy", "to_mat", "python3-scipy"),
])
def test_a_missing_optional_package_is_named(real_plant, monkeypatch, tmp_path, module, method,
                                             package):
    result, _ = real_plant
    for name in list(sys.modules):
        if name == module or name.startswith(module + "."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, module, None)  # import raises ImportError
    args = (tmp_path / "x.mat",) if method == "to_mat" else ()
    with pytest.raises(ImportError, match=package):
        getattr(result, method)(*args)
    assert not (tmp_path / "x.mat").exists()
