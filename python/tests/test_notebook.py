"""Layer: the example notebook `examples/tour.ipynb` runs top to bottom (nbclient, a fresh
ipykernel, cwd `examples/`); any cell that raises fails the test, naming the cell."""

from __future__ import annotations

import time

import pytest

from conftest import REPO

nbformat = pytest.importorskip("nbformat", reason="test.sh installs nbformat, nbclient and ipykernel")
nbclient = pytest.importorskip("nbclient")

NOTEBOOK = REPO / "examples" / "tour.ipynb"


def test_tour_notebook_runs_top_to_bottom() -> None:
    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), "the notebook is committed without outputs"
    start = time.monotonic()
    client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOK.parent)}})
    try:
        client.execute()
    except nbclient.exceptions.CellExecutionError as e:
        pytest.fail(f"{NOTEBOOK.name}: a cell failed:\n{e}")
    seconds = time.monotonic() - start
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert all(c.get("execution_count") for c in code), "every code cell ran"
    errors = [o for c in code for o in c.outputs if o.output_type == "error"]
    assert not errors
    # The pictures were drawn, and the tables shown.
    images = sum(1 for c in code for o in c.outputs if "image/png" in o.get("data", {}))
    assert images >= 5, f"{images} figures"
    assert any("text/html" in o.get("data", {}) for c in code for o in c.outputs)
    assert seconds < 90, f"the notebook took {seconds:.0f} s"
